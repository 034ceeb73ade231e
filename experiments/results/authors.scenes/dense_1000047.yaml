format: msdm-scene/1
name: dense_1000047
objects:
- class: master_chef_can
  xyz: [0.0366, 0.0837, 0.0]
  rpy_deg: [0.0, 0.0, -113.28]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1794, 0.2191, 0.0]
  rpy_deg: [0.0, 0.0, 119.21]
  scale: 0.9
- class: mug
  xyz: [0.1695, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, -27.27]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1688, 0.3532, 0.0]
  rpy_deg: [0.0, 0.0, -163.2]
  scale: 1.0
- class: chips_can
  xyz: [-0.3428, 0.1233, 0.0]
  rpy_deg: [0.0, 0.0, -68.59]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0648, 0.2521, 0.0]
  rpy_deg: [0.0, 0.0, 96.55]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2842, 0.2048, 0.0]
  rpy_deg: [0.0, 0.0, 107.88]
  scale: 1.0
- class: wood_block
  xyz: [0.3168, 0.0822, 0.0]
  rpy_deg: [0.0, 0.0, 116.52]
  scale: 1.0
- class: sugar_box
  xyz: [0.0104, 0.3489, 0.0]
  rpy_deg: [0.0, 0.0, -97.67]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2493, 0.2806, 0.0]
  rpy_deg: [0.0, 0.0, -142.41]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.088, 0.086, 0.0]
  rpy_deg: [0.0, 0.0, -120.1]
  scale: 0.9
- class: pudding_box
  xyz: [0.0437, 0.2891, 0.0]
  rpy_deg: [0.0, 0.0, 121.11]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0849, 0.3464, 0.0]
  rpy_deg: [0.0, 0.0, -100.62]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0567, 0.2462, 0.0]
  rpy_deg: [0.0, -0.01, -65.15]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2811, 0.3035, 0.0]
  rpy_deg: [0.0, 0.0, -104.04]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2563, 0.1172, 0.0]
  rpy_deg: [0.0, 0.0, 177.98]
  scale: 1.0
- class: chips_can
  xyz: [-0.0602, 0.178, 0.0]
  rpy_deg: [0.0, 0.0, -169.21]
  scale: 0.9
- class: sugar_box
  xyz: [0.1934, 0.0958, 0.0]
  rpy_deg: [0.0, 0.0, 13.4]
  scale: 1.1
- class: chips_can
  xyz: [0.3503, 0.29, 0.0]
  rpy_deg: [0.0, 0.0, 129.45]
  scale: 0.9
- class: chips_can
  xyz: [0.3323, 0.1954, 0.0]
  rpy_deg: [0.0, 0.0, 140.31]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0322, 0.1758, 0.0]
  rpy_deg: [0.0, 0.0, 115.74]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1797, 0.3606, 0.0]
  rpy_deg: [0.0, 0.0, 94.74]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1231, 0.0581, 0.0]
  rpy_deg: [0.0, 0.0, -4.41]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1728, 0.1135, 0.0]
  rpy_deg: [0.0, 0.0, 153.35]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3007, 0.0553, 0.0]
  rpy_deg: [0.0, 0.0, 43.49]
  scale: 1.0
