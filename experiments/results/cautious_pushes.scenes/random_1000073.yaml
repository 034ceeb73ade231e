format: msdm-scene/1
name: random_1000073
objects:
- class: chips_can
  xyz: [0.3466, 0.1579, 0.0]
  rpy_deg: [0.0, 0.0, 173.35]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1603, 0.2484, 0.0]
  rpy_deg: [0.0, 0.0, -131.64]
  scale: 1.1
- class: cracker_box
  xyz: [0.1922, 0.3201, 0.0]
  rpy_deg: [0.0, 0.01, 104.3]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3213, 0.2067, 0.0]
  rpy_deg: [0.0, 0.0, -111.13]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1147, 0.3404, 0.0]
  rpy_deg: [0.0, 0.0, 103.43]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0923, 0.1405, 0.0]
  rpy_deg: [0.0, -0.01, 93.37]
  scale: 1.0
- class: pudding_box
  xyz: [0.0238, 0.0993, 0.0]
  rpy_deg: [0.0, 0.0, 177.18]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2135, 0.0916, 0.0326]
  rpy_deg: [90.02, -3.72, 76.6]
  scale: 1.0
- class: cracker_box
  xyz: [0.0325, 0.2813, 0.0]
  rpy_deg: [0.01, 0.0, -143.77]
  scale: 1.0
- class: chips_can
  xyz: [0.1682, 0.0526, 0.0]
  rpy_deg: [0.0, 0.0, 97.88]
  scale: 0.9
- class: pudding_box
  xyz: [0.2892, 0.2123, 0.0]
  rpy_deg: [0.0, 0.0, 112.68]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.3152, 0.0981, 0.0]
  rpy_deg: [0.0, 0.0, -147.19]
  scale: 1.1
- class: chips_can
  xyz: [-0.3147, 0.3165, 0.0]
  rpy_deg: [0.0, 0.0, 37.23]
  scale: 1.1
