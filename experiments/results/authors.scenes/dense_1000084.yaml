format: msdm-scene/1
name: dense_1000084
objects:
- class: gelatin_box
  xyz: [-0.2033, 0.2189, 0.0]
  rpy_deg: [0.0, 0.0, -172.75]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2122, 0.3131, 0.0]
  rpy_deg: [0.0, 0.0, -19.2]
  scale: 0.9
- class: wood_block
  xyz: [0.1423, 0.1699, 0.0]
  rpy_deg: [0.0, 0.0, -20.2]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0445, 0.2577, 0.0]
  rpy_deg: [0.0, 0.01, 136.5]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0652, 0.1961, 0.0]
  rpy_deg: [0.0, 0.0, 175.49]
  scale: 1.0
- class: mug
  xyz: [-0.3174, 0.3211, 0.0]
  rpy_deg: [0.0, 0.0, -31.69]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2512, 0.1218, 0.0]
  rpy_deg: [0.0, 0.0, 24.53]
  scale: 1.0
- class: cracker_box
  xyz: [0.0809, 0.1184, 0.0]
  rpy_deg: [0.0, 0.0, 66.04]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2124, 0.1016, 0.0]
  rpy_deg: [0.0, 0.0, -56.22]
  scale: 0.9
- class: mug
  xyz: [0.3217, 0.3301, 0.0]
  rpy_deg: [0.0, 0.0, 151.23]
  scale: 0.9
- class: chips_can
  xyz: [0.2127, 0.2585, 0.0]
  rpy_deg: [0.0, 0.0, 85.44]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2776, 0.1982, 0.0]
  rpy_deg: [0.0, 0.0, 162.8]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0287, 0.3403, 0.0]
  rpy_deg: [0.0, 0.0, 4.25]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.094, 0.0817, 0.0]
  rpy_deg: [0.0, 0.0, -138.86]
  scale: 0.9
- class: wood_block
  xyz: [0.3241, 0.1954, 0.0]
  rpy_deg: [0.0, 0.0, 109.92]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2876, 0.0502, 0.0]
  rpy_deg: [0.0, 0.0, 114.52]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0106, 0.061, 0.0]
  rpy_deg: [0.0, 0.0, -12.9]
  scale: 1.0
- class: chips_can
  xyz: [-0.1251, 0.3557, 0.0]
  rpy_deg: [0.0, 0.0, -137.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1623, 0.0486, 0.0]
  rpy_deg: [0.0, 0.0, -86.3]
  scale: 1.0
- class: sugar_box
  xyz: [0.1194, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, 110.43]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.341, 0.0848, 0.0]
  rpy_deg: [0.0, 0.0, -138.28]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1324, 0.2857, 0.0]
  rpy_deg: [0.0, 0.0, -103.26]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1529, 0.1846, 0.0]
  rpy_deg: [0.0, 0.0, -20.92]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2516, 0.3184, 0.0]
  rpy_deg: [0.0, 0.0, 36.97]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.357, 0.1556, 0.0]
  rpy_deg: [0.0, 0.0, 62.24]
  scale: 1.1
