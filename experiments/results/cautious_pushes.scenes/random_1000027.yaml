format: msdm-scene/1
name: random_1000027
objects:
- class: mug
  xyz: [-0.3469, 0.1224, 0.0]
  rpy_deg: [0.0, 0.0, -5.37]
  scale: 1.0
- class: gelatin_box
  xyz: [0.204, 0.0928, 0.0]
  rpy_deg: [0.01, -0.02, 41.45]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3337, 0.2664, 0.0]
  rpy_deg: [0.0, 0.0, 14.09]
  scale: 0.9
- class: wood_block
  xyz: [0.1924, 0.2287, 0.0]
  rpy_deg: [0.0, 0.0, -51.28]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1177, 0.1705, 0.0]
  rpy_deg: [0.0, 0.0, -109.2]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2091, 0.1519, 0.0]
  rpy_deg: [0.0, 0.0, -86.56]
  scale: 1.0
- class: chips_can
  xyz: [0.3289, 0.2652, 0.0]
  rpy_deg: [0.0, 0.0, -42.29]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1089, 0.2993, 0.0]
  rpy_deg: [0.0, -0.01, -68.09]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1829, 0.3042, 0.0]
  rpy_deg: [0.0, 0.0, -4.53]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0055, 0.2818, 0.0293]
  rpy_deg: [90.02, 4.04, -50.09]
  scale: 0.9
- class: pudding_box
  xyz: [0.2828, 0.0701, 0.0]
  rpy_deg: [0.0, 0.0, 2.23]
  scale: 1.1
- class: mug
  xyz: [-0.0443, 0.086, 0.0]
  rpy_deg: [0.0, 0.0, 152.87]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2165, 0.3074, 0.0]
  rpy_deg: [-0.01, 0.0, -128.24]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0409, 0.3343, 0.0]
  rpy_deg: [0.0, 0.0, -62.89]
  scale: 0.9
