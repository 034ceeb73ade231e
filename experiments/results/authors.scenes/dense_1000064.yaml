format: msdm-scene/1
name: dense_1000064
objects:
- class: potted_meat_can
  xyz: [-0.339, 0.0807, 0.0]
  rpy_deg: [0.0, 0.0, 84.14]
  scale: 0.9
- class: wood_block
  xyz: [-0.279, 0.2285, 0.0]
  rpy_deg: [0.0, 0.0, -38.25]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1704, 0.1341, 0.0]
  rpy_deg: [0.0, 0.0, -173.24]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1831, 0.2173, 0.0]
  rpy_deg: [0.0, 0.0, -108.27]
  scale: 0.9
- class: chips_can
  xyz: [-0.1811, 0.3501, 0.0]
  rpy_deg: [0.0, 0.0, 94.25]
  scale: 1.0
- class: cracker_box
  xyz: [0.3147, 0.1108, 0.0]
  rpy_deg: [0.0, 0.0, 172.22]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0463, 0.279, 0.0]
  rpy_deg: [0.0, 0.0, 43.99]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1776, 0.0637, 0.0]
  rpy_deg: [0.0, 0.0, 145.42]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2111, 0.338, 0.0]
  rpy_deg: [0.0, 0.0, -114.42]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0935, 0.2223, 0.0]
  rpy_deg: [0.0, 0.0, 42.66]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3533, 0.1746, 0.0]
  rpy_deg: [0.0, 0.0, -165.87]
  scale: 0.9
- class: sugar_box
  xyz: [0.0426, 0.0627, 0.0]
  rpy_deg: [0.0, 0.0, -96.92]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0495, 0.0746, 0.0]
  rpy_deg: [0.0, 0.0, 55.25]
  scale: 0.9
- class: pudding_box
  xyz: [0.0311, 0.1475, 0.0]
  rpy_deg: [0.0, 0.0, 96.75]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1707, 0.1833, 0.0]
  rpy_deg: [0.0, 0.0, 20.72]
  scale: 1.0
- class: chips_can
  xyz: [0.3004, 0.2767, 0.0]
  rpy_deg: [0.0, 0.0, 162.51]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0416, 0.3599, 0.0]
  rpy_deg: [0.0, 0.0, 99.65]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0567, 0.2725, 0.0]
  rpy_deg: [0.0, 0.01, 35.33]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1011, 0.3103, 0.0]
  rpy_deg: [0.0, 0.0, 140.48]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2235, 0.1182, 0.0]
  rpy_deg: [0.0, 0.0, -177.68]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.299, 0.3462, 0.0]
  rpy_deg: [0.0, 0.0, 175.54]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1223, 0.332, 0.0]
  rpy_deg: [0.0, 0.0, -30.11]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2516, 0.1631, 0.0]
  rpy_deg: [0.0, 0.0, 167.49]
  scale: 0.9
- class: sugar_box
  xyz: [0.3409, 0.3346, 0.0]
  rpy_deg: [0.0, 0.0, 44.87]
  scale: 0.9
- class: pudding_box
  xyz: [0.2133, 0.0612, 0.0]
  rpy_deg: [0.0, 0.0, -50.43]
  scale: 0.9
