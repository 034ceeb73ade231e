format: msdm-scene/1
name: hard_7000089
objects:
- class: pudding_box
  xyz: [0.0029, 0.264, 0.0]
  rpy_deg: [0.0, 0.0, 20.03]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3238, 0.2929, 0.0]
  rpy_deg: [0.0, 0.0, 2.79]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0248, 0.077, 0.0]
  rpy_deg: [0.0, 0.0, 115.88]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2679, 0.0793, 0.0]
  rpy_deg: [0.0, 0.0, 33.39]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2574, 0.0943, 0.0]
  rpy_deg: [0.0, 0.0, 46.8]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.237, 0.2755, 0.0]
  rpy_deg: [0.0, 0.0, 110.01]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0527, 0.3323, 0.0]
  rpy_deg: [0.0, 0.0, -98.43]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1255, 0.2722, 0.0]
  rpy_deg: [0.0, 0.0, -108.53]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1527, 0.3342, 0.0]
  rpy_deg: [0.0, 0.0, -68.94]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1053, 0.238, 0.0]
  rpy_deg: [0.0, 0.0, -99.33]
  scale: 0.9
- class: sugar_box
  xyz: [0.0371, 0.1578, 0.0]
  rpy_deg: [0.0, 0.0, 63.82]
  scale: 1.0
- class: sugar_box
  xyz: [0.1049, 0.1142, 0.0]
  rpy_deg: [0.0, 0.0, 173.33]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1459, 0.1265, 0.0]
  rpy_deg: [0.0, 0.0, 51.75]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.3103, 0.3524, 0.0]
  rpy_deg: [0.0, 0.0, -173.69]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2362, 0.2858, 0.0]
  rpy_deg: [0.0, 0.0, -66.51]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0868, 0.3345, 0.0]
  rpy_deg: [0.0, 0.0, -142.77]
  scale: 1.1
- class: chips_can
  xyz: [0.1737, 0.1416, 0.0]
  rpy_deg: [0.0, 0.0, -111.86]
  scale: 0.9
- class: pudding_box
  xyz: [0.2965, 0.2339, 0.0]
  rpy_deg: [0.0, 0.0, -77.25]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3406, 0.1482, 0.0]
  rpy_deg: [0.0, 0.0, 152.22]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.34, 0.1497, 0.0]
  rpy_deg: [0.0, 0.0, 175.41]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2183, 0.3481, 0.0]
  rpy_deg: [0.0, 0.01, 73.33]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3753, 0.3246, 0.0]
  rpy_deg: [0.0, 0.0, 179.3]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3102, 0.0526, 0.0]
  rpy_deg: [0.0, 0.0, -134.14]
  scale: 0.9
- class: chips_can
  xyz: [0.1933, 0.0498, 0.0]
  rpy_deg: [0.0, 0.0, -125.38]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1832, 0.0541, 0.0]
  rpy_deg: [0.0, 0.0, 147.23]
  scale: 0.9
