format: msdm-scene/1
name: hard_6000189
objects:
- class: bleach_cleanser
  xyz: [-0.1617, 0.1238, 0.0]
  rpy_deg: [0.0, 0.0, -99.82]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1772, 0.2397, 0.0]
  rpy_deg: [0.0, 0.0, -77.74]
  scale: 1.1
- class: wood_block
  xyz: [0.0351, 0.0994, 0.0]
  rpy_deg: [0.0, 0.0, 165.04]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2448, 0.1102, 0.0]
  rpy_deg: [0.0, 0.0, 125.62]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3356, 0.2923, 0.0]
  rpy_deg: [0.0, 0.0, 60.58]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0916, 0.2825, 0.0]
  rpy_deg: [0.0, 0.0, -51.7]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2066, 0.3336, 0.0]
  rpy_deg: [0.0, 0.0, -78.84]
  scale: 0.9
- class: cracker_box
  xyz: [-0.3076, 0.095, 0.0]
  rpy_deg: [0.0, 0.0, -45.08]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3083, 0.2972, 0.0]
  rpy_deg: [0.0, 0.0, -28.47]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1991, 0.0697, 0.0]
  rpy_deg: [0.0, 0.0, 65.2]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0777, 0.073, 0.0]
  rpy_deg: [0.0, 0.0, -21.51]
  scale: 1.1
- class: chips_can
  xyz: [0.3021, 0.0436, 0.0]
  rpy_deg: [0.0, 0.0, 31.22]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1886, 0.3391, 0.0]
  rpy_deg: [0.0, 0.0, 88.59]
  scale: 1.1
- class: sugar_box
  xyz: [0.1534, 0.1642, 0.0]
  rpy_deg: [0.0, 0.0, 62.2]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0931, 0.3475, 0.0]
  rpy_deg: [0.0, 0.0, 100.9]
  scale: 1.1
- class: pudding_box
  xyz: [0.0765, 0.2641, 0.0]
  rpy_deg: [0.0, 0.0, 60.29]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0431, 0.358, 0.0]
  rpy_deg: [0.0, 0.0, -92.94]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.285, 0.3417, 0.0]
  rpy_deg: [0.0, 0.0, -41.68]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2701, 0.2468, 0.0]
  rpy_deg: [0.0, 0.0, 121.19]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0203, 0.2566, 0.0]
  rpy_deg: [0.0, 0.0, 164.82]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2904, 0.2389, 0.0]
  rpy_deg: [0.0, 0.0, -90.45]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1332, 0.0604, 0.0]
  rpy_deg: [0.0, 0.0, 75.24]
  scale: 1.1
- class: sugar_box
  xyz: [0.3528, 0.1467, 0.0]
  rpy_deg: [0.0, 0.0, 87.76]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3622, 0.2379, 0.0]
  rpy_deg: [0.0, 0.0, -136.77]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3444, 0.342, 0.0]
  rpy_deg: [0.0, -0.01, 66.95]
  scale: 1.1
