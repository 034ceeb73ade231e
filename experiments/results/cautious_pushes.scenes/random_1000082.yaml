format: msdm-scene/1
name: random_1000082
objects:
- class: tomato_soup_can
  xyz: [0.2994, 0.3, 0.0]
  rpy_deg: [0.0, 0.0, 95.25]
  scale: 1.1
- class: sugar_box
  xyz: [0.1139, 0.3432, 0.0]
  rpy_deg: [0.0, 0.0, -41.14]
  scale: 1.1
