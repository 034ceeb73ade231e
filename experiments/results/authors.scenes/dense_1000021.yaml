format: msdm-scene/1
name: dense_1000021
objects:
- class: chips_can
  xyz: [-0.0693, 0.0748, 0.0]
  rpy_deg: [0.0, 0.0, -66.25]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1443, 0.3075, 0.0]
  rpy_deg: [0.0, 0.01, 121.38]
  scale: 1.0
- class: cracker_box
  xyz: [0.064, 0.1603, 0.0]
  rpy_deg: [0.0, 0.0, -1.86]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1015, 0.2521, 0.0]
  rpy_deg: [0.0, 0.0, 102.12]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0318, 0.3205, 0.0]
  rpy_deg: [0.0, 0.0, -142.73]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2297, 0.2503, 0.0]
  rpy_deg: [0.0, 0.0, -144.95]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2963, 0.1715, 0.0]
  rpy_deg: [0.0, 0.0, 163.37]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2316, 0.294, 0.0]
  rpy_deg: [0.0, 0.0, 131.29]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2633, 0.0877, 0.0]
  rpy_deg: [0.0, 0.0, -36.5]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3254, 0.2107, 0.0]
  rpy_deg: [0.0, 0.0, -124.35]
  scale: 1.1
- class: chips_can
  xyz: [0.2918, 0.3435, 0.0]
  rpy_deg: [0.0, 0.0, -59.68]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3599, 0.0504, 0.0]
  rpy_deg: [-0.01, 0.0, 6.34]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1255, 0.1856, 0.0]
  rpy_deg: [0.0, 0.0, -114.72]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1582, 0.1822, 0.0]
  rpy_deg: [0.0, 0.0, -172.98]
  scale: 1.1
- class: mug
  xyz: [0.2055, 0.0805, 0.0]
  rpy_deg: [0.0, 0.0, -94.99]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0365, 0.1608, 0.0]
  rpy_deg: [0.0, 0.0, -20.97]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1456, 0.0869, 0.0]
  rpy_deg: [0.0, 0.0, 92.81]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1389, 0.3442, 0.0]
  rpy_deg: [0.0, 0.0, -140.89]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3403, 0.3299, 0.0]
  rpy_deg: [0.0, 0.0, -118.52]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3437, 0.277, 0.0]
  rpy_deg: [0.0, 0.0, -66.59]
  scale: 0.9
- class: sugar_box
  xyz: [0.3397, 0.1093, 0.0]
  rpy_deg: [0.0, 0.0, -175.66]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.213, 0.1982, 0.0]
  rpy_deg: [0.0, 0.0, -171.53]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0315, 0.2828, 0.0]
  rpy_deg: [0.0, 0.0, -57.48]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1249, 0.0463, 0.0]
  rpy_deg: [0.0, 0.0, 9.19]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0041, 0.0732, 0.0]
  rpy_deg: [0.0, 0.0, -7.11]
  scale: 1.1
