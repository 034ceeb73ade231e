format: msdm-scene/1
name: dense_1000002
objects:
- class: mug
  xyz: [0.244, 0.3299, 0.0]
  rpy_deg: [0.0, 0.0, -118.14]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2623, 0.1874, 0.0]
  rpy_deg: [0.0, 0.0, 43.08]
  scale: 0.9
- class: sugar_box
  xyz: [-0.188, 0.2489, 0.0]
  rpy_deg: [0.0, 0.0, -79.84]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0243, 0.2584, 0.0]
  rpy_deg: [0.0, 0.0, 157.64]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0846, 0.1216, 0.0]
  rpy_deg: [0.0, 0.0, -163.28]
  scale: 0.9
- class: pudding_box
  xyz: [0.1716, 0.1124, 0.0]
  rpy_deg: [0.0, -0.01, 57.11]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3224, 0.2552, 0.0]
  rpy_deg: [0.0, 0.0, 142.95]
  scale: 1.1
- class: chips_can
  xyz: [0.0721, 0.0814, 0.0]
  rpy_deg: [0.0, 0.0, 167.01]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1699, 0.1004, 0.0]
  rpy_deg: [0.0, 0.0, 41.36]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2845, 0.3161, 0.0]
  rpy_deg: [0.0, 0.0, -131.72]
  scale: 1.0
- class: sugar_box
  xyz: [0.1555, 0.237, 0.0]
  rpy_deg: [0.0, 0.0, 110.81]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3344, 0.1252, 0.0]
  rpy_deg: [0.0, 0.0, 4.21]
  scale: 1.1
- class: pudding_box
  xyz: [0.3452, 0.059, 0.0]
  rpy_deg: [0.0, 0.0, 17.62]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0049, 0.1369, 0.0]
  rpy_deg: [0.0, 0.0, -120.64]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2041, 0.1714, 0.0]
  rpy_deg: [0.0, 0.0, 130.99]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0452, 0.2523, 0.0]
  rpy_deg: [0.0, 0.0, -72.47]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0194, 0.3418, 0.0]
  rpy_deg: [0.0, 0.0, -103.99]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1371, 0.3403, 0.0]
  rpy_deg: [0.0, 0.0, 60.59]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1388, 0.3161, 0.0]
  rpy_deg: [0.0, 0.0, 178.88]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3562, 0.2508, 0.0]
  rpy_deg: [0.0, 0.0, 15.79]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2486, 0.1038, 0.0]
  rpy_deg: [0.0, 0.0, -139.43]
  scale: 1.0
- class: chips_can
  xyz: [0.0863, 0.1788, 0.0]
  rpy_deg: [0.0, 0.0, -89.7]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2641, 0.0607, 0.0]
  rpy_deg: [0.0, 0.0, -103.87]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1468, 0.0569, 0.0]
  rpy_deg: [0.0, 0.0, -33.45]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0453, 0.0504, 0.0]
  rpy_deg: [0.0, 0.0, -94.28]
  scale: 1.1
