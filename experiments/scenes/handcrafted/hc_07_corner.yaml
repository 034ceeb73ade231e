format: msdm-scene/1
name: hc_07_corner
objects:
- class: tuna_fish_can
  xyz: [0.3535, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [0.1915, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.317, 0.252, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.0924, 0.0506, 0.0]
  rpy_deg: [0.0, 0.0, 69.51]
  scale: 1.0
