format: msdm-scene/1
name: hard_7000174
objects:
- class: cracker_box
  xyz: [0.312, 0.0905, 0.0]
  rpy_deg: [0.0, 0.0, -2.57]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2502, 0.0965, 0.0]
  rpy_deg: [0.0, 0.0, -123.65]
  scale: 1.1
- class: master_chef_can
  xyz: [0.061, 0.2896, 0.0]
  rpy_deg: [0.0, 0.0, 66.87]
  scale: 1.0
- class: sugar_box
  xyz: [0.2158, 0.1067, 0.0]
  rpy_deg: [0.0, 0.0, -38.44]
  scale: 1.0
- class: chips_can
  xyz: [0.012, 0.1062, 0.0]
  rpy_deg: [0.0, 0.0, 159.6]
  scale: 1.1
- class: mug
  xyz: [0.2595, 0.3302, 0.0]
  rpy_deg: [0.0, 0.0, 28.03]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0904, 0.1358, 0.0]
  rpy_deg: [0.0, 0.0, 150.83]
  scale: 1.1
- class: mug
  xyz: [-0.1369, 0.3114, 0.0]
  rpy_deg: [0.0, 0.0, 174.17]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1179, 0.0826, 0.0]
  rpy_deg: [0.0, 0.0, -164.47]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0538, 0.2591, 0.0]
  rpy_deg: [0.0, 0.01, 67.73]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2682, 0.2608, 0.0]
  rpy_deg: [0.0, 0.0, -132.99]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2432, 0.2504, 0.0]
  rpy_deg: [0.0, 0.0, -121.39]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.0582, 0.0365, 0.0]
  rpy_deg: [0.0, 0.0, 95.67]
  scale: 0.9
- class: chips_can
  xyz: [-0.1427, 0.0568, 0.0]
  rpy_deg: [0.0, 0.0, 178.13]
  scale: 0.9
- class: pudding_box
  xyz: [-0.334, 0.3015, 0.0]
  rpy_deg: [0.0, 0.0, 124.13]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1525, 0.2837, 0.0]
  rpy_deg: [0.0, 0.0, 173.51]
  scale: 1.0
- class: mug
  xyz: [0.3452, 0.3271, 0.0]
  rpy_deg: [0.0, 0.0, -107.54]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1758, 0.2592, 0.0]
  rpy_deg: [0.0, 0.0, -127.22]
  scale: 1.0
- class: sugar_box
  xyz: [0.132, 0.1701, 0.0]
  rpy_deg: [0.0, 0.0, 94.5]
  scale: 1.1
- class: chips_can
  xyz: [-0.1844, 0.1623, 0.0]
  rpy_deg: [0.0, 0.0, 81.24]
  scale: 1.0
- class: mug
  xyz: [-0.0406, 0.3393, 0.0]
  rpy_deg: [0.0, 0.0, 35.86]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3254, 0.2376, 0.0]
  rpy_deg: [0.0, 0.0, 102.73]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.22, 0.3489, 0.0]
  rpy_deg: [-0.01, 0.0, -37.9]
  scale: 0.9
- class: chips_can
  xyz: [-0.3298, 0.1497, 0.0]
  rpy_deg: [0.0, 0.0, 112.8]
  scale: 0.9
- class: pudding_box
  xyz: [0.1185, 0.3713, 0.0]
  rpy_deg: [0.0, 0.0, -93.61]
  scale: 1.0
