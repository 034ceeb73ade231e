format: msdm-scene/1
name: dense_1000074
objects:
- class: cracker_box
  xyz: [0.1052, 0.211, 0.0]
  rpy_deg: [0.0, 0.0, -143.6]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0091, 0.3037, 0.0]
  rpy_deg: [0.0, 0.0, -158.48]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2707, 0.1081, 0.0]
  rpy_deg: [0.0, 0.0, 12.15]
  scale: 1.1
- class: wood_block
  xyz: [-0.2701, 0.2695, 0.0]
  rpy_deg: [0.0, 0.0, -47.31]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.097, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, 0.97]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0185, 0.0607, 0.0]
  rpy_deg: [0.0, 0.0, -90.18]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1225, 0.1168, 0.0]
  rpy_deg: [0.0, 0.0, 68.58]
  scale: 0.9
- class: wood_block
  xyz: [0.2948, 0.1723, 0.0]
  rpy_deg: [0.0, 0.0, -64.47]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0056, 0.1811, 0.0]
  rpy_deg: [-0.01, 0.0, -171.72]
  scale: 0.9
- class: chips_can
  xyz: [-0.3322, 0.1992, 0.0]
  rpy_deg: [0.0, 0.0, -29.87]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2021, 0.2269, 0.0]
  rpy_deg: [0.0, 0.0, -41.91]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2175, 0.0693, 0.0]
  rpy_deg: [0.0, 0.0, 7.85]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.1298, 0.1997, 0.0]
  rpy_deg: [0.0, 0.0, -22.47]
  scale: 1.0
- class: master_chef_can
  xyz: [0.1843, 0.3256, 0.0]
  rpy_deg: [0.0, 0.0, -143.12]
  scale: 1.0
- class: mug
  xyz: [0.3412, 0.2753, 0.0]
  rpy_deg: [0.0, 0.0, 104.27]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0748, 0.3424, 0.0]
  rpy_deg: [0.0, 0.0, -134.92]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1807, 0.3102, 0.0]
  rpy_deg: [0.0, 0.0, -159.18]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1851, 0.0577, 0.0]
  rpy_deg: [0.0, 0.0, -82.36]
  scale: 1.0
- class: pudding_box
  xyz: [0.3603, 0.066, 0.0]
  rpy_deg: [0.0, 0.0, -13.0]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3471, 0.3477, 0.0]
  rpy_deg: [0.0, 0.0, -173.13]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1338, 0.0566, 0.0]
  rpy_deg: [0.0, 0.0, -88.4]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2038, 0.1851, 0.0]
  rpy_deg: [0.0, 0.0, 158.61]
  scale: 1.1
