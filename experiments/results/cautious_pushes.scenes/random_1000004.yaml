format: msdm-scene/1
name: random_1000004
objects:
- class: sugar_box
  xyz: [-0.2595, 0.2129, 0.0]
  rpy_deg: [0.0, 0.0, 149.96]
  scale: 0.9
- class: chips_can
  xyz: [-0.0248, 0.302, 0.0408]
  rpy_deg: [90.0, 0.0, 40.84]
  scale: 1.1
- class: chips_can
  xyz: [0.1941, 0.2181, 0.0]
  rpy_deg: [0.0, 0.0, -81.8]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2474, 0.1345, 0.0]
  rpy_deg: [0.0, 0.0, -159.7]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0586, 0.1846, 0.0]
  rpy_deg: [0.0, 0.0, 34.37]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3158, 0.0932, 0.0]
  rpy_deg: [0.0, 0.0, 57.04]
  scale: 0.9
