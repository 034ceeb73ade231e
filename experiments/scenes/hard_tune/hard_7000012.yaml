format: msdm-scene/1
name: hard_7000012
objects:
- class: cracker_box
  xyz: [0.2031, 0.1187, 0.0]
  rpy_deg: [0.0, 0.0, 56.47]
  scale: 1.1
- class: sugar_box
  xyz: [0.0576, 0.1255, 0.0]
  rpy_deg: [0.0, 0.0, 11.53]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2618, 0.1072, 0.0]
  rpy_deg: [0.0, 0.0, -162.0]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3179, 0.3249, 0.0]
  rpy_deg: [0.0, 0.0, 90.19]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0521, 0.0803, 0.0]
  rpy_deg: [0.0, 0.0, -70.48]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1634, 0.2763, 0.0]
  rpy_deg: [0.0, 0.0, -54.18]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1466, 0.2927, 0.0]
  rpy_deg: [0.0, 0.0, 150.26]
  scale: 1.0
- class: chips_can
  xyz: [-0.1767, 0.1296, 0.0]
  rpy_deg: [0.0, 0.0, 53.21]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.076, 0.3492, 0.0]
  rpy_deg: [0.0, 0.0, 40.72]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0473, 0.2579, 0.0]
  rpy_deg: [0.0, 0.0, 34.69]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2539, 0.3681, 0.0]
  rpy_deg: [0.0, -0.01, -87.03]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2812, 0.2991, 0.0]
  rpy_deg: [0.0, 0.0, 6.96]
  scale: 1.0
- class: chips_can
  xyz: [0.3521, 0.0531, 0.0]
  rpy_deg: [0.0, 0.0, -161.57]
  scale: 1.1
- class: wood_block
  xyz: [0.1333, 0.0729, 0.0]
  rpy_deg: [0.0, 0.0, -34.25]
  scale: 0.9
- class: sugar_box
  xyz: [0.3111, 0.1487, 0.0]
  rpy_deg: [0.0, 0.0, 44.76]
  scale: 1.1
- class: mug
  xyz: [0.0545, 0.2609, 0.0]
  rpy_deg: [0.0, 0.0, -143.96]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0289, 0.3553, 0.0]
  rpy_deg: [0.0, 0.0, -100.53]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2021, 0.2475, 0.0]
  rpy_deg: [0.0, 0.0, 142.91]
  scale: 1.0
- class: sugar_box
  xyz: [-0.328, 0.0482, 0.0]
  rpy_deg: [0.0, 0.0, 72.13]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.248, 0.2508, 0.0]
  rpy_deg: [0.0, 0.0, 98.81]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.332, 0.2475, 0.0]
  rpy_deg: [0.0, 0.0, 121.1]
  scale: 1.0
- class: chips_can
  xyz: [-0.1633, 0.0515, 0.0]
  rpy_deg: [0.0, 0.0, -94.88]
  scale: 1.0
- class: chips_can
  xyz: [-0.3494, 0.1452, 0.0]
  rpy_deg: [0.0, 0.0, 49.66]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3455, 0.3283, 0.0]
  rpy_deg: [0.0, 0.0, 163.46]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1997, 0.3607, 0.0]
  rpy_deg: [0.0, 0.0, 112.87]
  scale: 1.0
