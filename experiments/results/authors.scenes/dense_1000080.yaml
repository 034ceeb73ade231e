format: msdm-scene/1
name: dense_1000080
objects:
- class: cracker_box
  xyz: [-0.0019, 0.2458, 0.0]
  rpy_deg: [0.0, 0.0, 159.53]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3225, 0.1523, 0.0]
  rpy_deg: [0.0, 0.0, 138.35]
  scale: 0.9
- class: pudding_box
  xyz: [0.2117, 0.12, 0.0]
  rpy_deg: [0.0, 0.0, 172.25]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2911, 0.151, 0.0]
  rpy_deg: [0.0, 0.0, -168.27]
  scale: 1.1
- class: wood_block
  xyz: [0.0687, 0.1737, 0.0]
  rpy_deg: [0.0, 0.0, 149.76]
  scale: 1.1
- class: wood_block
  xyz: [-0.1051, 0.3083, 0.0]
  rpy_deg: [0.0, 0.0, -178.62]
  scale: 1.0
- class: pudding_box
  xyz: [0.3348, 0.0616, 0.0]
  rpy_deg: [0.0, 0.0, 13.13]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1434, 0.1874, 0.0]
  rpy_deg: [0.0, 0.0, 156.29]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3058, 0.0522, 0.0]
  rpy_deg: [0.0, 0.0, -135.9]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2205, 0.0553, 0.0]
  rpy_deg: [0.0, 0.0, -151.82]
  scale: 1.1
- class: pudding_box
  xyz: [0.2296, 0.2575, 0.0]
  rpy_deg: [0.0, 0.0, 109.22]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2465, 0.3103, 0.0]
  rpy_deg: [0.0, 0.0, -98.27]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1229, 0.334, 0.0]
  rpy_deg: [0.0, 0.0, -143.82]
  scale: 1.0
- class: mug
  xyz: [-0.2196, 0.2257, 0.0]
  rpy_deg: [0.0, 0.0, -78.49]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3407, 0.2831, 0.0]
  rpy_deg: [0.0, 0.0, -156.25]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0621, 0.0872, 0.0]
  rpy_deg: [0.0, 0.0, -52.92]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3266, 0.2394, 0.0]
  rpy_deg: [0.0, 0.0, 110.86]
  scale: 0.9
- class: chips_can
  xyz: [0.3366, 0.349, 0.0]
  rpy_deg: [0.0, 0.0, -4.87]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0429, 0.0654, 0.0]
  rpy_deg: [0.0, 0.0, 145.93]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0932, 0.0389, 0.0]
  rpy_deg: [0.0, 0.0, -117.6]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2443, 0.3419, 0.0]
  rpy_deg: [0.0, 0.0, -70.68]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1468, 0.1424, 0.0]
  rpy_deg: [0.0, 0.0, 152.97]
  scale: 1.0
- class: chips_can
  xyz: [0.2752, 0.0446, 0.0]
  rpy_deg: [0.0, 0.0, -97.01]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3497, 0.1506, 0.0]
  rpy_deg: [0.0, 0.0, 36.45]
  scale: 1.1
