format: msdm-scene/1
name: random_1000003
objects:
- class: potted_meat_can
  xyz: [0.2915, 0.1282, 0.0]
  rpy_deg: [0.0, 0.0, 28.91]
  scale: 1.0
- class: wood_block
  xyz: [-0.2405, 0.1336, 0.0]
  rpy_deg: [0.0, 0.0, -153.01]
  scale: 1.0
