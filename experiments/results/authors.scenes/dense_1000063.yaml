format: msdm-scene/1
name: dense_1000063
objects:
- class: pudding_box
  xyz: [0.1028, 0.3297, 0.0]
  rpy_deg: [0.0, 0.0, 61.63]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2654, 0.0716, 0.0]
  rpy_deg: [0.0, 0.0, 16.61]
  scale: 1.0
- class: pudding_box
  xyz: [0.1959, 0.0473, 0.0]
  rpy_deg: [0.0, 0.0, -60.76]
  scale: 1.0
- class: chips_can
  xyz: [0.3327, 0.238, 0.0]
  rpy_deg: [0.0, 0.0, -19.97]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1814, 0.1282, 0.0]
  rpy_deg: [0.0, 0.0, 16.98]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0437, 0.2324, 0.0]
  rpy_deg: [0.0, 0.0, -118.9]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1122, 0.3309, 0.0]
  rpy_deg: [0.0, 0.0, 124.9]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3255, 0.3316, 0.0]
  rpy_deg: [0.0, 0.0, -179.19]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1326, 0.1157, 0.0]
  rpy_deg: [-0.01, 0.0, -160.85]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2378, 0.1699, 0.0]
  rpy_deg: [0.0, 0.0, -175.82]
  scale: 1.0
- class: wood_block
  xyz: [0.0149, 0.1007, 0.0]
  rpy_deg: [0.0, 0.0, -148.78]
  scale: 0.9
- class: mug
  xyz: [0.0919, 0.1975, 0.0]
  rpy_deg: [0.0, 0.0, 176.21]
  scale: 0.9
- class: mug
  xyz: [0.2115, 0.2648, 0.0]
  rpy_deg: [0.0, 0.0, -88.67]
  scale: 1.1
- class: wood_block
  xyz: [0.3342, 0.0731, 0.0]
  rpy_deg: [0.0, 0.0, -156.82]
  scale: 0.9
- class: cracker_box
  xyz: [-0.223, 0.284, 0.0]
  rpy_deg: [0.0, 0.0, -124.18]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2854, 0.1358, 0.0]
  rpy_deg: [0.0, 0.0, -64.8]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2578, 0.0882, 0.0]
  rpy_deg: [0.0, 0.0, 28.98]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.098, 0.1736, 0.0]
  rpy_deg: [0.0, 0.0, 28.21]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3511, 0.0883, 0.0]
  rpy_deg: [0.0, 0.0, 122.27]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1966, 0.0854, 0.0]
  rpy_deg: [0.0, 0.0, 176.33]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0031, 0.3218, 0.0]
  rpy_deg: [0.0, 0.0, -2.3]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3425, 0.1867, 0.0]
  rpy_deg: [0.0, 0.0, 140.85]
  scale: 1.0
- class: pudding_box
  xyz: [0.1001, 0.2705, 0.0]
  rpy_deg: [0.0, 0.0, -103.98]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3482, 0.3508, 0.0]
  rpy_deg: [0.0, 0.0, -42.51]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1918, 0.355, 0.0]
  rpy_deg: [0.0, 0.0, -102.75]
  scale: 0.9
