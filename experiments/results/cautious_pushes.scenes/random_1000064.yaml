format: msdm-scene/1
name: random_1000064
objects:
- class: potted_meat_can
  xyz: [-0.3292, 0.085, 0.0]
  rpy_deg: [0.0, 0.0, 84.14]
  scale: 1.1
- class: wood_block
  xyz: [-0.2202, 0.1004, 0.0425]
  rpy_deg: [-129.3, 89.99, -89.62]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2682, 0.1133, 0.0]
  rpy_deg: [0.0, 0.0, -74.67]
  scale: 1.0
- class: chips_can
  xyz: [0.1872, 0.2742, 0.0]
  rpy_deg: [0.0, 0.0, 98.32]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1795, 0.3341, 0.0]
  rpy_deg: [0.0, 0.0, 20.47]
  scale: 1.0
- class: cracker_box
  xyz: [0.1496, 0.0594, 0.027]
  rpy_deg: [-99.79, 90.0, 25.74]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0388, 0.3255, 0.0]
  rpy_deg: [0.0, 0.0, 106.12]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2549, 0.2137, 0.0]
  rpy_deg: [0.0, 0.0, -27.06]
  scale: 1.0
- class: chips_can
  xyz: [0.2938, 0.2279, 0.0]
  rpy_deg: [0.0, 0.0, -30.97]
  scale: 1.0
