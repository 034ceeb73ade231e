format: msdm-scene/1
name: random_1000037
objects:
- class: wood_block
  xyz: [-0.0354, 0.1053, 0.0]
  rpy_deg: [0.0, 0.0, -51.8]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1831, 0.0758, 0.0]
  rpy_deg: [0.0, 0.0, 157.33]
  scale: 1.1
