format: msdm-scene/1
name: dense_1000060
objects:
- class: pudding_box
  xyz: [-0.3024, 0.1437, 0.0]
  rpy_deg: [0.0, 0.0, -158.1]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2002, 0.136, 0.0]
  rpy_deg: [0.0, 0.0, 45.51]
  scale: 1.1
- class: chips_can
  xyz: [-0.0601, 0.2206, 0.0]
  rpy_deg: [0.0, 0.0, -171.21]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0144, 0.3312, 0.0]
  rpy_deg: [0.0, 0.0, 114.78]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0888, 0.2516, 0.0]
  rpy_deg: [0.0, 0.0, 10.89]
  scale: 1.0
- class: pudding_box
  xyz: [0.3322, 0.2947, 0.0]
  rpy_deg: [0.0, 0.0, 143.99]
  scale: 1.1
- class: cracker_box
  xyz: [0.1935, 0.2728, 0.0]
  rpy_deg: [0.0, 0.0, 32.53]
  scale: 1.1
- class: cracker_box
  xyz: [0.156, 0.0927, 0.0]
  rpy_deg: [0.0, 0.0, 83.35]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3227, 0.2731, 0.0]
  rpy_deg: [0.0, 0.0, 144.68]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3482, 0.0664, 0.0]
  rpy_deg: [0.0, 0.0, -175.94]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.027, 0.1273, 0.0]
  rpy_deg: [0.0, 0.0, -164.02]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2992, 0.0563, 0.0]
  rpy_deg: [0.0, 0.0, 113.0]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2015, 0.2929, 0.0]
  rpy_deg: [0.0, 0.0, -5.05]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3177, 0.1839, 0.0]
  rpy_deg: [0.0, 0.0, 152.87]
  scale: 1.1
- class: chips_can
  xyz: [-0.1503, 0.2025, 0.0]
  rpy_deg: [0.0, 0.0, -99.61]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2084, 0.3656, 0.0]
  rpy_deg: [0.0, 0.0, -101.11]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1069, 0.3539, 0.0]
  rpy_deg: [0.0, 0.0, 14.92]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2844, 0.0473, 0.0]
  rpy_deg: [0.0, 0.0, 5.08]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2377, 0.3616, 0.0]
  rpy_deg: [0.0, 0.0, 64.01]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0379, 0.0367, 0.0]
  rpy_deg: [0.0, 0.0, -90.35]
  scale: 0.9
- class: pudding_box
  xyz: [0.0272, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, -172.77]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1014, 0.1637, 0.0]
  rpy_deg: [0.0, 0.0, 97.39]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3546, 0.3266, 0.0]
  rpy_deg: [0.0, 0.0, 5.37]
  scale: 0.9
