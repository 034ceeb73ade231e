format: msdm-scene/1
name: random_1000045
objects:
- class: potted_meat_can
  xyz: [0.2922, 0.2418, 0.025]
  rpy_deg: [178.76, 89.99, -128.9]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1092, 0.1993, 0.0]
  rpy_deg: [0.0, 0.0, -137.04]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1509, 0.0819, 0.0]
  rpy_deg: [0.0, 0.0, -60.14]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0654, 0.3066, 0.0]
  rpy_deg: [0.0, 0.0, -173.0]
  scale: 1.1
- class: chips_can
  xyz: [-0.325, 0.1423, 0.0]
  rpy_deg: [0.0, 0.0, -136.18]
  scale: 1.1
- class: sugar_box
  xyz: [0.3002, 0.095, 0.0]
  rpy_deg: [0.0, 0.0, -115.4]
  scale: 0.9
- class: chips_can
  xyz: [0.1619, 0.3287, 0.0]
  rpy_deg: [0.0, 0.0, -160.58]
  scale: 0.9
