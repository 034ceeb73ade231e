format: msdm-scene/1
name: random_1000017
objects:
- class: mug
  xyz: [-0.3429, 0.159, 0.0]
  rpy_deg: [0.0, 0.0, 95.16]
  scale: 0.9
- class: chips_can
  xyz: [-0.1485, 0.1288, 0.0]
  rpy_deg: [0.0, 0.0, -153.1]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2414, 0.316, 0.0]
  rpy_deg: [0.0, 0.0, -22.0]
  scale: 1.1
- class: chips_can
  xyz: [0.082, 0.2753, 0.0]
  rpy_deg: [0.0, 0.0, 10.01]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.231, 0.1118, 0.0]
  rpy_deg: [0.0, 0.0, -38.75]
  scale: 0.9
