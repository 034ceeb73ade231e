format: msdm-scene/1
name: random_1000080
objects:
- class: cracker_box
  xyz: [-0.0019, 0.2458, 0.0]
  rpy_deg: [0.0, 0.0, 159.53]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2051, 0.108, 0.0]
  rpy_deg: [0.0, 0.0, 172.25]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0807, 0.3411, 0.0154]
  rpy_deg: [114.74, 90.0, -26.74]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2929, 0.1172, 0.0]
  rpy_deg: [0.0, 0.0, 6.67]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.326, 0.2101, 0.0]
  rpy_deg: [0.0, 0.0, -8.9]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1513, 0.1401, 0.0]
  rpy_deg: [0.0, 0.0, 147.83]
  scale: 1.1
- class: sugar_box
  xyz: [0.0746, 0.0671, 0.019]
  rpy_deg: [156.13, 90.0, -137.89]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2236, 0.2169, 0.0]
  rpy_deg: [0.0, 0.0, -10.66]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1952, 0.2999, 0.0]
  rpy_deg: [0.0, 0.0, -156.25]
  scale: 1.1
