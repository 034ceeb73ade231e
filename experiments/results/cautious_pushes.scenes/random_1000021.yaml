format: msdm-scene/1
name: random_1000021
objects:
- class: chips_can
  xyz: [-0.0686, 0.0777, 0.0]
  rpy_deg: [0.0, 0.0, -66.25]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2898, 0.2084, 0.0]
  rpy_deg: [0.0, 0.0, 136.54]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1923, 0.287, 0.0]
  rpy_deg: [0.0, 0.0, -66.67]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2799, 0.1221, 0.0]
  rpy_deg: [0.0, 0.0, -16.03]
  scale: 0.9
- class: cracker_box
  xyz: [0.0886, 0.2089, 0.0]
  rpy_deg: [0.0, 0.0, 57.0]
  scale: 0.9
- class: wood_block
  xyz: [0.1124, 0.2927, 0.0]
  rpy_deg: [0.0, 0.0, -130.68]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0645, 0.3065, 0.0]
  rpy_deg: [0.0, 0.0, -76.64]
  scale: 1.1
- class: cracker_box
  xyz: [0.2701, 0.3046, 0.0]
  rpy_deg: [0.0, 0.0, -32.24]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3626, 0.1575, 0.0]
  rpy_deg: [0.0, 0.0, -22.54]
  scale: 1.1
