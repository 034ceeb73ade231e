format: msdm-scene/1
name: dense_1000011
objects:
- class: bleach_cleanser
  xyz: [-0.0607, 0.1007, 0.0]
  rpy_deg: [0.0, 0.0, 173.35]
  scale: 1.1
- class: cracker_box
  xyz: [0.1501, 0.2002, 0.0]
  rpy_deg: [0.0, 0.0, -23.73]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3227, 0.1805, 0.0]
  rpy_deg: [0.0, 0.0, -3.27]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2107, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, -111.51]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0023, 0.3439, 0.0]
  rpy_deg: [0.0, 0.0, -27.89]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.324, 0.1038, 0.0]
  rpy_deg: [0.0, 0.0, -112.25]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0977, 0.1956, 0.0]
  rpy_deg: [0.0, 0.0, 106.77]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2292, 0.0824, 0.0]
  rpy_deg: [0.0, 0.0, 45.54]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3048, 0.3249, 0.0]
  rpy_deg: [0.0, 0.0, -43.17]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2168, 0.0637, 0.0]
  rpy_deg: [0.0, 0.01, -28.8]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0336, 0.2358, 0.0]
  rpy_deg: [0.0, 0.0, 31.05]
  scale: 1.0
- class: cracker_box
  xyz: [-0.3005, 0.2122, 0.0]
  rpy_deg: [0.0, 0.0, -96.59]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1148, 0.0711, 0.0]
  rpy_deg: [0.0, 0.0, 56.46]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1113, 0.2961, 0.0]
  rpy_deg: [0.0, 0.0, -11.54]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3329, 0.3278, 0.0]
  rpy_deg: [0.0, 0.0, -70.33]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0755, 0.2994, 0.0]
  rpy_deg: [0.0, 0.0, -135.33]
  scale: 0.9
- class: chips_can
  xyz: [0.1594, 0.3433, 0.0]
  rpy_deg: [0.0, 0.0, -42.21]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2473, 0.2653, 0.0]
  rpy_deg: [0.0, 0.0, 77.55]
  scale: 1.0
