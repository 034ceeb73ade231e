format: msdm-scene/1
name: hard_7000147
objects:
- class: gelatin_box
  xyz: [0.3158, 0.3312, 0.0]
  rpy_deg: [0.0, -0.01, 70.85]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1903, 0.2672, 0.0]
  rpy_deg: [0.0, 0.0, -143.21]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.3132, 0.2799, 0.0]
  rpy_deg: [0.0, 0.0, -63.24]
  scale: 1.1
- class: wood_block
  xyz: [-0.1955, 0.1121, 0.0]
  rpy_deg: [0.0, 0.0, 138.88]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0637, 0.2474, 0.0]
  rpy_deg: [0.0, 0.0, -166.67]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0184, 0.2805, 0.0]
  rpy_deg: [0.0, 0.0, -35.96]
  scale: 1.0
- class: cracker_box
  xyz: [0.1076, 0.1098, 0.0]
  rpy_deg: [0.0, 0.0, -25.1]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0941, 0.2529, 0.0]
  rpy_deg: [0.0, 0.0, 53.81]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.3441, 0.2548, 0.0]
  rpy_deg: [0.0, 0.0, 153.18]
  scale: 1.0
- class: mug
  xyz: [-0.0634, 0.351, 0.0]
  rpy_deg: [0.0, 0.0, -46.12]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1909, 0.3231, 0.0]
  rpy_deg: [0.0, 0.0, -126.16]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2253, 0.0791, 0.0]
  rpy_deg: [0.0, 0.0, 136.66]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0187, 0.0795, 0.0]
  rpy_deg: [0.0, 0.0, 23.7]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2817, 0.1501, 0.0]
  rpy_deg: [0.0, 0.0, 120.43]
  scale: 0.9
- class: wood_block
  xyz: [0.3444, 0.1417, 0.0]
  rpy_deg: [0.0, 0.0, 166.02]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1035, 0.3421, 0.0]
  rpy_deg: [0.0, 0.0, 169.53]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3286, 0.0759, 0.0]
  rpy_deg: [0.0, 0.0, -157.49]
  scale: 1.0
- class: cracker_box
  xyz: [-0.092, 0.1097, 0.0]
  rpy_deg: [0.0, 0.0, 17.19]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2539, 0.2846, 0.0]
  rpy_deg: [0.0, 0.0, -155.14]
  scale: 0.9
- class: sugar_box
  xyz: [0.037, 0.1616, 0.0]
  rpy_deg: [0.0, 0.0, 107.38]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3468, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, 121.44]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1779, 0.2337, 0.0]
  rpy_deg: [0.0, 0.0, 48.72]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2518, 0.2329, 0.0]
  rpy_deg: [0.0, 0.0, -75.08]
  scale: 0.9
