format: msdm-scene/1
name: random_1000031
objects:
- class: cracker_box
  xyz: [-0.1686, 0.2877, 0.0]
  rpy_deg: [0.0, 0.0, 114.89]
  scale: 1.1
- class: chips_can
  xyz: [0.0943, 0.0906, 0.0]
  rpy_deg: [0.0, 0.0, -91.32]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3085, 0.0317, 0.0]
  rpy_deg: [0.01, 0.01, -76.12]
  scale: 1.0
- class: wood_block
  xyz: [0.3202, 0.3331, 0.0]
  rpy_deg: [0.0, 0.0, -43.82]
  scale: 0.9
