format: msdm-scene/1
name: dense_1000001
objects:
- class: wood_block
  xyz: [0.144, 0.2024, 0.0]
  rpy_deg: [0.0, 0.0, -100.37]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2829, 0.324, 0.0]
  rpy_deg: [0.0, 0.0, 21.0]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0433, 0.1379, 0.0]
  rpy_deg: [0.0, 0.0, -168.11]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3131, 0.1718, 0.0]
  rpy_deg: [0.0, 0.0, -70.49]
  scale: 1.1
- class: sugar_box
  xyz: [0.0366, 0.0995, 0.0]
  rpy_deg: [0.0, 0.0, 3.5]
  scale: 1.0
- class: cracker_box
  xyz: [0.0092, 0.3118, 0.0]
  rpy_deg: [0.0, 0.0, 106.54]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3048, 0.1791, 0.0]
  rpy_deg: [0.0, 0.0, -106.45]
  scale: 1.1
- class: mug
  xyz: [0.2835, 0.2899, 0.0]
  rpy_deg: [0.0, 0.0, 25.03]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1526, 0.121, 0.0]
  rpy_deg: [0.0, 0.0, -10.34]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1091, 0.0572, 0.0]
  rpy_deg: [0.0, 0.0, 81.75]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2655, 0.0676, 0.0]
  rpy_deg: [0.0, 0.0, -111.38]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1423, 0.3491, 0.0]
  rpy_deg: [0.0, 0.0, -155.21]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1274, 0.2355, 0.0]
  rpy_deg: [0.0, 0.0, 176.28]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3374, 0.0596, 0.0]
  rpy_deg: [0.0, 0.0, 29.82]
  scale: 1.0
- class: sugar_box
  xyz: [0.0377, 0.2114, 0.0]
  rpy_deg: [0.0, 0.0, -126.14]
  scale: 0.9
- class: pudding_box
  xyz: [0.276, 0.3607, 0.0]
  rpy_deg: [0.0, 0.0, -106.02]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.217, 0.0748, 0.0]
  rpy_deg: [0.0, 0.0, 8.43]
  scale: 1.0
- class: wood_block
  xyz: [-0.1625, 0.3392, 0.0]
  rpy_deg: [0.0, 0.0, 169.19]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2003, 0.244, 0.0]
  rpy_deg: [0.0, 0.0, -10.83]
  scale: 1.0
- class: chips_can
  xyz: [0.2044, 0.2972, 0.0]
  rpy_deg: [0.0, 0.0, -146.05]
  scale: 0.9
