format: msdm-scene/1
name: hard_6000096
objects:
- class: sugar_box
  xyz: [-0.2863, 0.0645, 0.0]
  rpy_deg: [0.0, 0.0, 173.7]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1466, 0.3089, 0.0]
  rpy_deg: [0.0, 0.0, -78.58]
  scale: 0.9
- class: pudding_box
  xyz: [0.2483, 0.2923, 0.0]
  rpy_deg: [0.0, 0.0, 153.74]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0431, 0.3226, 0.0]
  rpy_deg: [0.0, 0.0, 5.46]
  scale: 1.1
- class: chips_can
  xyz: [0.328, 0.147, 0.0]
  rpy_deg: [0.0, 0.0, 95.95]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0349, 0.0998, 0.0]
  rpy_deg: [0.0, 0.0, 1.69]
  scale: 0.9
- class: cracker_box
  xyz: [0.0962, 0.1167, 0.0]
  rpy_deg: [0.0, 0.0, -56.47]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3316, 0.2595, 0.0]
  rpy_deg: [0.0, 0.0, 81.72]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1076, 0.2395, 0.0]
  rpy_deg: [0.0, 0.01, -97.74]
  scale: 1.1
- class: cracker_box
  xyz: [0.2104, 0.0827, 0.0]
  rpy_deg: [0.0, 0.0, 111.83]
  scale: 1.0
- class: mug
  xyz: [-0.309, 0.3362, 0.0]
  rpy_deg: [0.0, 0.0, 60.19]
  scale: 0.9
- class: mug
  xyz: [-0.0509, 0.2485, 0.0]
  rpy_deg: [0.0, 0.0, 72.75]
  scale: 1.0
- class: gelatin_box
  xyz: [0.187, 0.3459, 0.0]
  rpy_deg: [0.0, 0.0, -34.31]
  scale: 1.0
- class: chips_can
  xyz: [-0.177, 0.1155, 0.0]
  rpy_deg: [0.0, 0.0, 123.77]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3354, 0.1445, 0.0]
  rpy_deg: [0.0, 0.0, -66.47]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.3469, 0.3469, 0.0]
  rpy_deg: [0.0, 0.0, -39.62]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2526, 0.2805, 0.0]
  rpy_deg: [0.0, 0.0, -31.32]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1287, 0.0351, 0.0]
  rpy_deg: [0.0, 0.0, -82.1]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1683, 0.2362, 0.0]
  rpy_deg: [0.0, 0.0, 153.38]
  scale: 0.9
- class: chips_can
  xyz: [0.3149, 0.048, 0.0]
  rpy_deg: [0.0, 0.0, 173.51]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0085, 0.1761, 0.0]
  rpy_deg: [0.0, 0.0, 94.94]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1192, 0.3313, 0.0]
  rpy_deg: [0.0, 0.0, -23.6]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.346, 0.2519, 0.0]
  rpy_deg: [0.0, 0.0, 172.65]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1919, 0.2415, 0.0]
  rpy_deg: [0.0, 0.0, -131.5]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0524, 0.3527, 0.0]
  rpy_deg: [0.0, 0.0, -77.18]
  scale: 1.0
