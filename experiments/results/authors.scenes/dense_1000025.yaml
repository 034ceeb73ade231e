format: msdm-scene/1
name: dense_1000025
objects:
- class: potted_meat_can
  xyz: [0.0063, 0.1812, 0.0]
  rpy_deg: [0.0, 0.01, -120.36]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2187, 0.1286, 0.0]
  rpy_deg: [0.0, 0.0, -11.89]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0509, 0.2811, 0.0]
  rpy_deg: [0.0, 0.0, -107.56]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3193, 0.247, 0.0]
  rpy_deg: [0.0, 0.0, -117.35]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1376, 0.1789, 0.0]
  rpy_deg: [0.0, 0.0, -108.79]
  scale: 1.1
- class: mug
  xyz: [0.0815, 0.2405, 0.0]
  rpy_deg: [0.0, 0.0, -82.66]
  scale: 1.0
- class: sugar_box
  xyz: [0.3379, 0.3448, 0.0]
  rpy_deg: [0.0, 0.0, -94.27]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2935, 0.1399, 0.0]
  rpy_deg: [0.0, 0.0, 30.73]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2081, 0.3122, 0.0]
  rpy_deg: [0.0, 0.0, 141.69]
  scale: 0.9
- class: chips_can
  xyz: [0.3481, 0.1568, 0.0]
  rpy_deg: [0.0, 0.0, -130.35]
  scale: 1.1
- class: mug
  xyz: [0.1728, 0.0995, 0.0]
  rpy_deg: [0.0, 0.0, -153.42]
  scale: 1.0
- class: wood_block
  xyz: [-0.2754, 0.3272, 0.0]
  rpy_deg: [0.0, 0.0, -145.47]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0633, 0.0787, 0.0]
  rpy_deg: [0.0, 0.0, -77.35]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1861, 0.1762, 0.0]
  rpy_deg: [0.0, 0.0, 75.48]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2822, 0.2163, 0.0]
  rpy_deg: [0.0, 0.0, -48.3]
  scale: 1.0
- class: pudding_box
  xyz: [0.2991, 0.0776, 0.0]
  rpy_deg: [0.0, 0.0, -64.93]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1884, 0.3392, 0.0]
  rpy_deg: [0.0, 0.0, 38.53]
  scale: 1.1
- class: chips_can
  xyz: [0.2569, 0.1198, 0.0]
  rpy_deg: [0.0, 0.0, -72.88]
  scale: 0.9
- class: mug
  xyz: [0.1308, 0.3472, 0.0]
  rpy_deg: [0.0, 0.0, -107.62]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0014, 0.3591, 0.0]
  rpy_deg: [0.0, 0.0, 95.36]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3372, 0.0834, 0.0]
  rpy_deg: [0.0, 0.0, 138.12]
  scale: 1.0
- class: sugar_box
  xyz: [0.0658, 0.1183, 0.0]
  rpy_deg: [0.0, 0.0, -71.07]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3599, 0.241, 0.0]
  rpy_deg: [0.0, 0.0, 69.39]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1158, 0.3596, 0.0]
  rpy_deg: [0.0, 0.0, 87.53]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1075, 0.2299, 0.0]
  rpy_deg: [0.0, 0.0, -94.73]
  scale: 1.0
