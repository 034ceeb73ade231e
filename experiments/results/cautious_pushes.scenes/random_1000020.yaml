format: msdm-scene/1
name: random_1000020
objects:
- class: tuna_fish_can
  xyz: [-0.2252, 0.177, 0.0]
  rpy_deg: [0.0, 0.0, -30.94]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0525, 0.2888, 0.0]
  rpy_deg: [0.0, 0.0, -42.59]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3345, 0.0832, 0.0]
  rpy_deg: [0.0, 0.0, 119.9]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1105, 0.3217, 0.0]
  rpy_deg: [0.0, 0.0, -108.2]
  scale: 1.1
- class: pudding_box
  xyz: [0.3328, 0.0591, 0.0]
  rpy_deg: [0.0, 0.0, 96.41]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0216, 0.0919, 0.0]
  rpy_deg: [0.0, 0.0, 52.66]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3219, 0.1926, 0.0]
  rpy_deg: [0.0, 0.0, -104.56]
  scale: 1.0
- class: cracker_box
  xyz: [0.2435, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, 61.26]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0936, 0.2126, 0.0]
  rpy_deg: [0.0, 0.0, 164.84]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1537, 0.1091, 0.0]
  rpy_deg: [0.0, 0.0, 41.94]
  scale: 1.1
- class: wood_block
  xyz: [-0.3053, 0.2876, 0.0]
  rpy_deg: [0.0, 0.0, -98.27]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2097, 0.0601, 0.0]
  rpy_deg: [0.0, 0.0, -169.89]
  scale: 0.9
