format: msdm-scene/1
name: random_1000026
objects:
- class: tuna_fish_can
  xyz: [-0.2788, 0.1337, 0.0]
  rpy_deg: [0.0, 0.0, 49.07]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1244, 0.1026, 0.0]
  rpy_deg: [0.0, 0.0, 168.14]
  scale: 1.1
