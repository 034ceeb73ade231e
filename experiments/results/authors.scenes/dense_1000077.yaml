format: msdm-scene/1
name: dense_1000077
objects:
- class: potted_meat_can
  xyz: [0.1661, 0.0826, 0.0]
  rpy_deg: [0.0, 0.0, 148.89]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3214, 0.3056, 0.0]
  rpy_deg: [0.0, 0.0, -85.45]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1917, 0.1995, 0.0]
  rpy_deg: [0.0, 0.0, 34.45]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1793, 0.1028, 0.0]
  rpy_deg: [0.0, 0.0, 70.85]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3342, 0.3402, 0.0]
  rpy_deg: [0.0, 0.0, -88.43]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0785, 0.1058, 0.0]
  rpy_deg: [0.0, 0.0, 150.85]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0878, 0.2556, 0.0]
  rpy_deg: [0.0, 0.0, 77.1]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3154, 0.0798, 0.0]
  rpy_deg: [0.0, 0.0, 37.58]
  scale: 1.0
- class: chips_can
  xyz: [-0.181, 0.228, 0.0]
  rpy_deg: [0.0, 0.0, -64.87]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0741, 0.138, 0.0]
  rpy_deg: [0.0, 0.0, -112.53]
  scale: 1.0
- class: cracker_box
  xyz: [0.0672, 0.3046, 0.0]
  rpy_deg: [0.0, 0.0, 47.33]
  scale: 1.0
- class: master_chef_can
  xyz: [0.292, 0.0823, 0.0]
  rpy_deg: [0.0, 0.0, -177.98]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0921, 0.3247, 0.0]
  rpy_deg: [0.0, 0.0, -100.91]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2924, 0.2525, 0.0]
  rpy_deg: [0.0, 0.0, -132.76]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1921, 0.3518, 0.0]
  rpy_deg: [0.0, 0.0, -111.83]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2634, 0.1744, 0.0]
  rpy_deg: [0.0, 0.0, 110.01]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2076, 0.3102, 0.0]
  rpy_deg: [0.0, 0.0, -67.05]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0086, 0.2094, 0.0]
  rpy_deg: [0.0, 0.0, 107.94]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0432, 0.0446, 0.0]
  rpy_deg: [0.0, 0.0, -64.08]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2555, 0.1649, 0.0]
  rpy_deg: [0.0, 0.0, -36.32]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2123, 0.0324, 0.0]
  rpy_deg: [0.0, 0.0, -76.06]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0228, 0.0652, 0.0]
  rpy_deg: [0.0, 0.0, 2.67]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1039, 0.3645, 0.0]
  rpy_deg: [0.0, 0.0, -109.13]
  scale: 1.0
- class: sugar_box
  xyz: [0.3482, 0.1496, 0.0]
  rpy_deg: [0.0, 0.0, -154.9]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2531, 0.3297, 0.0]
  rpy_deg: [0.0, 0.0, 25.11]
  scale: 0.9
