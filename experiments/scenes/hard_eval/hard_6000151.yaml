format: msdm-scene/1
name: hard_6000151
objects:
- class: master_chef_can
  xyz: [-0.0563, 0.1422, 0.0]
  rpy_deg: [0.0, 0.0, -16.48]
  scale: 1.1
- class: pudding_box
  xyz: [0.1894, 0.305, 0.0]
  rpy_deg: [0.0, 0.0, -55.21]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2421, 0.3184, 0.0]
  rpy_deg: [0.0, 0.0, -172.17]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2579, 0.0849, 0.0]
  rpy_deg: [0.0, 0.0, -3.28]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.297, 0.1288, 0.0]
  rpy_deg: [0.0, 0.0, -33.11]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0627, 0.3157, 0.0]
  rpy_deg: [0.0, 0.0, 136.36]
  scale: 1.0
- class: chips_can
  xyz: [0.1513, 0.0683, 0.0]
  rpy_deg: [0.0, 0.0, 98.68]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0338, 0.0717, 0.0]
  rpy_deg: [0.0, 0.0, 49.13]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0721, 0.3391, 0.0]
  rpy_deg: [0.0, 0.0, 173.93]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2955, 0.2449, 0.0]
  rpy_deg: [0.0, 0.0, 83.09]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3175, 0.2769, 0.0]
  rpy_deg: [0.0, 0.0, -70.28]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1432, 0.239, 0.0]
  rpy_deg: [0.0, 0.0, 68.12]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1076, 0.1518, 0.0]
  rpy_deg: [0.0, 0.0, 103.91]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0263, 0.2497, 0.0]
  rpy_deg: [0.0, 0.0, -137.86]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2311, 0.2631, 0.0]
  rpy_deg: [0.0, 0.0, 21.2]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2997, 0.3565, 0.0]
  rpy_deg: [0.0, 0.01, -78.13]
  scale: 1.0
- class: chips_can
  xyz: [-0.0922, 0.0435, 0.0]
  rpy_deg: [0.0, 0.0, -170.65]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1823, 0.1431, 0.0]
  rpy_deg: [0.0, 0.0, -142.6]
  scale: 1.1
- class: chips_can
  xyz: [0.3508, 0.0601, 0.0]
  rpy_deg: [0.0, 0.0, -111.44]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3327, 0.3519, 0.0]
  rpy_deg: [0.0, 0.0, -113.59]
  scale: 1.0
- class: pudding_box
  xyz: [0.1371, 0.2223, 0.0]
  rpy_deg: [0.0, 0.0, 91.02]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1579, 0.3375, 0.0]
  rpy_deg: [0.0, 0.0, -10.3]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1686, 0.3623, 0.0]
  rpy_deg: [0.0, 0.0, 179.47]
  scale: 0.9
- class: sugar_box
  xyz: [0.2148, 0.1089, 0.0]
  rpy_deg: [0.0, 0.0, 11.34]
  scale: 1.1
