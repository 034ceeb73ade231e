format: msdm-scene/1
name: dense_1000050
objects:
- class: tomato_soup_can
  xyz: [0.1702, 0.1268, 0.0]
  rpy_deg: [0.0, 0.0, 97.25]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0444, 0.1781, 0.0]
  rpy_deg: [0.0, 0.0, 148.95]
  scale: 1.0
- class: mug
  xyz: [0.0009, 0.0821, 0.0]
  rpy_deg: [0.0, 0.0, -174.87]
  scale: 1.1
- class: wood_block
  xyz: [-0.0648, 0.323, 0.0]
  rpy_deg: [0.0, 0.0, -146.65]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2858, 0.2406, 0.0]
  rpy_deg: [0.0, 0.0, -100.66]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1128, 0.2928, 0.0]
  rpy_deg: [0.0, 0.01, 141.18]
  scale: 1.0
- class: mug
  xyz: [0.3017, 0.0487, 0.0]
  rpy_deg: [0.0, 0.0, -8.62]
  scale: 1.0
- class: wood_block
  xyz: [-0.3004, 0.2352, 0.0]
  rpy_deg: [0.0, 0.0, -130.87]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.154, 0.1411, 0.0]
  rpy_deg: [0.0, 0.0, -31.6]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1892, 0.2864, 0.0]
  rpy_deg: [0.0, 0.01, -79.13]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2667, 0.1178, 0.0]
  rpy_deg: [0.0, 0.0, -71.89]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3056, 0.329, 0.0]
  rpy_deg: [0.0, 0.0, 124.04]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1758, 0.3404, 0.0]
  rpy_deg: [0.0, 0.0, 43.63]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1903, 0.2156, 0.0]
  rpy_deg: [0.0, 0.0, 166.1]
  scale: 0.9
- class: sugar_box
  xyz: [0.1432, 0.0525, 0.0]
  rpy_deg: [0.0, 0.0, 49.29]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.028, 0.3456, 0.0]
  rpy_deg: [0.0, 0.0, -2.89]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.26, 0.1356, 0.0]
  rpy_deg: [0.0, 0.0, -128.29]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1403, 0.2443, 0.0]
  rpy_deg: [0.0, 0.0, 41.57]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3123, 0.3419, 0.0]
  rpy_deg: [0.0, 0.0, 114.07]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0895, 0.3304, 0.0]
  rpy_deg: [0.0, 0.0, -25.19]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.028, 0.2282, 0.0]
  rpy_deg: [0.0, 0.0, 121.53]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1217, 0.0609, 0.0]
  rpy_deg: [0.0, 0.0, 114.04]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3622, 0.1211, 0.0]
  rpy_deg: [0.0, 0.0, -177.95]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1014, 0.2638, 0.0]
  rpy_deg: [0.0, 0.0, 39.91]
  scale: 0.9
