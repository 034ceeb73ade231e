format: msdm-scene/1
name: hard_7000035
objects:
- class: cracker_box
  xyz: [0.333, 0.0982, 0.0]
  rpy_deg: [0.0, 0.0, -3.17]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2159, 0.2258, 0.0]
  rpy_deg: [0.0, 0.0, 90.31]
  scale: 1.1
- class: pudding_box
  xyz: [-0.337, 0.2802, 0.0]
  rpy_deg: [0.0, 0.0, -11.49]
  scale: 1.0
- class: pudding_box
  xyz: [0.0776, 0.3001, 0.0]
  rpy_deg: [0.0, 0.0, 137.66]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1093, 0.0912, 0.0]
  rpy_deg: [0.0, 0.0, 37.75]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1531, 0.2697, 0.0]
  rpy_deg: [0.0, -0.01, 29.52]
  scale: 0.9
- class: wood_block
  xyz: [0.1012, 0.1025, 0.0]
  rpy_deg: [0.0, 0.0, -140.44]
  scale: 1.0
- class: chips_can
  xyz: [-0.311, 0.1258, 0.0]
  rpy_deg: [0.0, 0.0, 43.03]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.202, 0.3002, 0.0]
  rpy_deg: [0.0, 0.0, 95.98]
  scale: 1.1
- class: pudding_box
  xyz: [0.3398, 0.2877, 0.0]
  rpy_deg: [0.0, 0.0, -102.28]
  scale: 0.9
- class: chips_can
  xyz: [0.1824, 0.1448, 0.0]
  rpy_deg: [0.0, 0.0, 57.55]
  scale: 1.1
- class: wood_block
  xyz: [-0.0262, 0.1294, 0.0]
  rpy_deg: [0.0, 0.0, -46.59]
  scale: 1.0
- class: wood_block
  xyz: [-0.2189, 0.0787, 0.0]
  rpy_deg: [0.0, 0.0, -56.63]
  scale: 0.9
- class: chips_can
  xyz: [-0.3396, 0.0497, 0.0]
  rpy_deg: [0.0, 0.0, 24.99]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0253, 0.2716, 0.0]
  rpy_deg: [0.0, 0.0, 177.74]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2393, 0.0414, 0.0]
  rpy_deg: [0.0, 0.0, 96.59]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2309, 0.2725, 0.0]
  rpy_deg: [0.0, 0.0, 6.17]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0759, 0.3707, 0.0]
  rpy_deg: [0.0, 0.0, 103.02]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0756, 0.3493, 0.0]
  rpy_deg: [0.0, 0.0, -103.21]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0139, 0.0602, 0.0]
  rpy_deg: [0.0, 0.0, -50.99]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3735, 0.3476, 0.0]
  rpy_deg: [0.0, 0.0, -179.54]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2192, 0.3452, 0.0]
  rpy_deg: [0.0, 0.0, 64.54]
  scale: 0.9
- class: sugar_box
  xyz: [0.2525, 0.132, 0.0]
  rpy_deg: [0.0, 0.0, 150.56]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3029, 0.3489, 0.0]
  rpy_deg: [0.0, 0.01, -70.58]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1157, 0.2291, 0.0]
  rpy_deg: [0.0, 0.0, 101.63]
  scale: 0.9
