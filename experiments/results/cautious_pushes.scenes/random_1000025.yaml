format: msdm-scene/1
name: random_1000025
objects:
- class: potted_meat_can
  xyz: [0.0288, 0.2226, 0.0275]
  rpy_deg: [-170.78, 89.99, 68.86]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2147, 0.1314, 0.0]
  rpy_deg: [0.0, 0.0, -34.9]
  scale: 1.1
- class: cracker_box
  xyz: [0.293, 0.1952, 0.0]
  rpy_deg: [0.0, 0.0, 171.9]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1491, 0.1602, 0.0]
  rpy_deg: [0.0, 0.0, -150.14]
  scale: 1.1
- class: wood_block
  xyz: [0.1274, 0.2268, 0.0]
  rpy_deg: [0.0, 0.0, -32.99]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3009, 0.0626, 0.0]
  rpy_deg: [0.0, 0.0, 170.78]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1444, 0.0687, 0.0]
  rpy_deg: [0.0, 0.0, 24.5]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2216, 0.2801, 0.0]
  rpy_deg: [0.0, 0.0, 119.5]
  scale: 1.0
