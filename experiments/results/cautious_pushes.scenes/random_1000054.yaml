format: msdm-scene/1
name: random_1000054
objects:
- class: potted_meat_can
  xyz: [-0.1981, 0.1305, 0.0]
  rpy_deg: [0.0, 0.0, -168.31]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0481, 0.0683, 0.0]
  rpy_deg: [0.0, 0.0, -34.76]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1252, 0.3081, 0.0]
  rpy_deg: [0.0, 0.0, 83.84]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2764, 0.1686, 0.0]
  rpy_deg: [0.0, 0.0, -177.53]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2675, 0.2535, 0.0]
  rpy_deg: [0.0, 0.0, -117.79]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1529, 0.1642, 0.0]
  rpy_deg: [0.0, 0.0, 62.7]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0703, 0.1234, 0.0]
  rpy_deg: [0.0, 0.0, 65.93]
  scale: 1.0
- class: wood_block
  xyz: [0.061, 0.317, 0.0]
  rpy_deg: [0.0, 0.0, -167.49]
  scale: 1.1
- class: chips_can
  xyz: [-0.0214, 0.2565, 0.0]
  rpy_deg: [0.0, 0.0, -161.83]
  scale: 1.0
