format: msdm-scene/1
name: dense_1000033
objects:
- class: tomato_soup_can
  xyz: [-0.1731, 0.1828, 0.0]
  rpy_deg: [0.0, 0.0, 171.51]
  scale: 1.0
- class: cracker_box
  xyz: [0.1706, 0.122, 0.0]
  rpy_deg: [0.0, 0.0, -9.4]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3251, 0.2205, 0.0]
  rpy_deg: [0.0, 0.0, -84.38]
  scale: 0.9
- class: chips_can
  xyz: [0.2184, 0.3278, 0.0]
  rpy_deg: [0.0, 0.0, 167.61]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0535, 0.0741, 0.0]
  rpy_deg: [0.0, 0.0, -15.34]
  scale: 1.1
- class: chips_can
  xyz: [0.3027, 0.1759, 0.0]
  rpy_deg: [0.0, 0.0, 98.43]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1561, 0.2955, 0.0]
  rpy_deg: [0.0, 0.0, -35.95]
  scale: 1.1
- class: wood_block
  xyz: [-0.041, 0.2944, 0.0]
  rpy_deg: [0.0, 0.0, 107.71]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1017, 0.2821, 0.0]
  rpy_deg: [0.0, 0.0, -116.97]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2604, 0.0992, 0.0]
  rpy_deg: [0.0, 0.01, 67.14]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2814, 0.1097, 0.0]
  rpy_deg: [0.0, 0.0, 131.72]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0852, 0.2108, 0.0]
  rpy_deg: [0.0, 0.0, -126.2]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1706, 0.0924, 0.0]
  rpy_deg: [0.0, 0.0, 40.23]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3347, 0.057, 0.0]
  rpy_deg: [0.0, 0.0, 33.64]
  scale: 1.0
- class: mug
  xyz: [0.0546, 0.0694, 0.0]
  rpy_deg: [0.0, 0.0, -54.21]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2774, 0.3336, 0.0]
  rpy_deg: [0.0, 0.0, -152.0]
  scale: 1.0
- class: wood_block
  xyz: [0.0297, 0.2078, 0.0]
  rpy_deg: [0.0, 0.0, -128.52]
  scale: 1.1
- class: mug
  xyz: [0.2876, 0.26, 0.0]
  rpy_deg: [0.0, 0.0, 27.56]
  scale: 1.0
- class: mug
  xyz: [-0.2438, 0.2394, 0.0]
  rpy_deg: [0.0, 0.0, -14.41]
  scale: 0.9
- class: chips_can
  xyz: [-0.2178, 0.0482, 0.0]
  rpy_deg: [0.0, 0.0, 84.38]
  scale: 0.9
