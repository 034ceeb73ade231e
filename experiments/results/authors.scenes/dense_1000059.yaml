format: msdm-scene/1
name: dense_1000059
objects:
- class: bleach_cleanser
  xyz: [-0.0248, 0.2334, 0.0]
  rpy_deg: [0.0, 0.0, 28.33]
  scale: 0.9
- class: mug
  xyz: [0.3094, 0.123, 0.0]
  rpy_deg: [0.0, 0.0, -57.77]
  scale: 1.1
- class: chips_can
  xyz: [0.1824, 0.1959, 0.0]
  rpy_deg: [0.0, 0.0, 131.78]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0015, 0.0931, 0.0]
  rpy_deg: [0.0, 0.0, -116.85]
  scale: 0.9
- class: pudding_box
  xyz: [0.3113, 0.3009, 0.0]
  rpy_deg: [0.0, 0.0, -150.07]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0673, 0.3318, 0.0]
  rpy_deg: [0.0, 0.0, -90.26]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1508, 0.0839, 0.0]
  rpy_deg: [0.0, 0.0, 50.19]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3204, 0.0707, 0.0]
  rpy_deg: [0.0, 0.0, -55.09]
  scale: 1.0
- class: chips_can
  xyz: [0.1669, 0.3298, 0.0]
  rpy_deg: [0.0, 0.0, 166.11]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1871, 0.2695, 0.0]
  rpy_deg: [0.0, 0.0, -166.6]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2108, 0.1662, 0.0]
  rpy_deg: [0.0, 0.0, -81.52]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1052, 0.118, 0.0]
  rpy_deg: [0.0, 0.0, 111.04]
  scale: 1.1
- class: chips_can
  xyz: [-0.326, 0.1654, 0.0]
  rpy_deg: [0.0, 0.0, 52.97]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0506, 0.2377, 0.0]
  rpy_deg: [0.0, 0.0, 35.04]
  scale: 1.1
- class: wood_block
  xyz: [-0.3121, 0.3246, 0.0]
  rpy_deg: [0.0, 0.0, 117.88]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1819, 0.065, 0.0]
  rpy_deg: [0.0, 0.0, 9.22]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2797, 0.1891, 0.0]
  rpy_deg: [0.0, 0.0, -38.15]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2323, 0.2694, 0.0]
  rpy_deg: [0.0, 0.0, -28.54]
  scale: 1.0
- class: mug
  xyz: [-0.0898, 0.3229, 0.0]
  rpy_deg: [0.0, 0.0, -175.09]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1078, 0.0508, 0.0]
  rpy_deg: [0.0, 0.0, 174.31]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2632, 0.2557, 0.0]
  rpy_deg: [0.0, 0.0, -38.9]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.094, 0.1836, 0.0]
  rpy_deg: [0.0, -0.01, -44.1]
  scale: 1.0
