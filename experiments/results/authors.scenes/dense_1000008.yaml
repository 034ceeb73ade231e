format: msdm-scene/1
name: dense_1000008
objects:
- class: chips_can
  xyz: [0.03, 0.2656, 0.0]
  rpy_deg: [0.0, 0.0, 165.02]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0957, 0.3421, 0.0]
  rpy_deg: [0.0, 0.0, -98.45]
  scale: 1.0
- class: wood_block
  xyz: [0.1695, 0.2383, 0.0]
  rpy_deg: [0.0, 0.0, -92.32]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1854, 0.0938, 0.0]
  rpy_deg: [0.0, 0.0, 62.66]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1719, 0.2729, 0.0]
  rpy_deg: [0.0, 0.0, 12.68]
  scale: 1.0
- class: chips_can
  xyz: [0.0301, 0.1026, 0.0]
  rpy_deg: [0.0, 0.0, 22.72]
  scale: 1.1
- class: mug
  xyz: [-0.1206, 0.3342, 0.0]
  rpy_deg: [0.0, 0.0, 19.08]
  scale: 0.9
- class: pudding_box
  xyz: [0.3144, 0.0917, 0.0]
  rpy_deg: [0.0, 0.0, 151.93]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3333, 0.108, 0.0]
  rpy_deg: [0.0, 0.0, -158.24]
  scale: 1.0
- class: gelatin_box
  xyz: [0.279, 0.2884, 0.0]
  rpy_deg: [0.0, 0.0, -100.44]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2829, 0.2708, 0.0]
  rpy_deg: [0.0, 0.0, 71.07]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1999, 0.1538, 0.0]
  rpy_deg: [0.0, 0.0, -11.66]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2848, 0.2192, 0.0]
  rpy_deg: [0.0, 0.0, -118.27]
  scale: 0.9
- class: mug
  xyz: [-0.1147, 0.0832, 0.0]
  rpy_deg: [0.0, 0.0, 166.9]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0817, 0.1757, 0.0]
  rpy_deg: [0.0, 0.01, 85.76]
  scale: 1.1
- class: mug
  xyz: [-0.0578, 0.219, 0.0]
  rpy_deg: [0.0, 0.0, -76.58]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3448, 0.3219, 0.0]
  rpy_deg: [0.0, 0.0, 149.25]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2545, 0.0704, 0.0]
  rpy_deg: [0.0, 0.0, -94.63]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.3417, 0.209, 0.0]
  rpy_deg: [0.0, 0.0, -122.44]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3294, 0.3378, 0.0]
  rpy_deg: [0.0, 0.0, 60.88]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2097, 0.3758, 0.0]
  rpy_deg: [0.0, 0.0, 93.75]
  scale: 1.0
- class: sugar_box
  xyz: [0.0453, 0.0341, 0.0]
  rpy_deg: [0.0, 0.0, 106.63]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2623, 0.1357, 0.0]
  rpy_deg: [0.0, 0.0, -8.33]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0784, 0.1517, 0.0]
  rpy_deg: [0.0, 0.0, -130.39]
  scale: 0.9
- class: mug
  xyz: [0.1925, 0.3576, 0.0]
  rpy_deg: [0.0, 0.0, -29.02]
  scale: 0.9
