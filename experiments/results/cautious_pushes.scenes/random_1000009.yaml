format: msdm-scene/1
name: random_1000009
objects:
- class: gelatin_box
  xyz: [-0.1006, 0.1022, 0.0]
  rpy_deg: [0.0, 0.0, 156.48]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1733, 0.1787, 0.0]
  rpy_deg: [0.0, 0.0, 163.29]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0297, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, -115.23]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1577, 0.1674, 0.0]
  rpy_deg: [0.0, 0.0, 45.95]
  scale: 0.9
- class: pudding_box
  xyz: [0.2705, 0.1856, 0.0]
  rpy_deg: [0.0, 0.0, 132.03]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0927, 0.3232, 0.0]
  rpy_deg: [0.0, 0.0, 69.47]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0465, 0.1309, 0.0]
  rpy_deg: [0.0, 0.0, -151.51]
  scale: 1.1
- class: pudding_box
  xyz: [0.3153, 0.1476, 0.0]
  rpy_deg: [0.0, 0.0, -37.25]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1656, 0.3051, 0.0]
  rpy_deg: [0.0, 0.0, -111.77]
  scale: 1.1
- class: wood_block
  xyz: [-0.039, 0.0708, 0.0]
  rpy_deg: [0.0, 0.0, 145.94]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2895, 0.268, 0.0]
  rpy_deg: [0.0, 0.0, -128.62]
  scale: 0.9
