format: msdm-scene/1
name: dense_1000078
objects:
- class: tomato_soup_can
  xyz: [-0.0499, 0.1022, 0.0]
  rpy_deg: [0.0, 0.0, -31.28]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.124, 0.2961, 0.0]
  rpy_deg: [0.0, 0.0, 87.84]
  scale: 1.0
- class: pudding_box
  xyz: [-0.362, 0.214, 0.0]
  rpy_deg: [0.0, 0.0, 18.45]
  scale: 0.9
- class: chips_can
  xyz: [-0.0439, 0.333, 0.0]
  rpy_deg: [0.0, 0.0, -11.25]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2863, 0.2977, 0.0]
  rpy_deg: [0.0, 0.0, -14.6]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2143, 0.1653, 0.0]
  rpy_deg: [0.0, 0.0, -79.97]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3226, 0.2546, 0.0]
  rpy_deg: [0.0, 0.0, -95.25]
  scale: 1.0
- class: wood_block
  xyz: [0.0175, 0.1523, 0.0]
  rpy_deg: [0.0, 0.0, 109.37]
  scale: 0.9
- class: cracker_box
  xyz: [0.2091, 0.1328, 0.0]
  rpy_deg: [0.0, 0.0, 135.11]
  scale: 1.1
- class: chips_can
  xyz: [-0.3519, 0.06, 0.0]
  rpy_deg: [0.0, 0.0, -24.66]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1061, 0.2072, 0.0]
  rpy_deg: [0.0, 0.0, -50.79]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1671, 0.0771, 0.0]
  rpy_deg: [0.0, 0.0, 28.31]
  scale: 1.0
- class: wood_block
  xyz: [0.3215, 0.0673, 0.0]
  rpy_deg: [0.0, 0.0, -110.19]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1259, 0.2109, 0.0]
  rpy_deg: [0.0, 0.0, -148.31]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0573, 0.232, 0.0]
  rpy_deg: [0.0, 0.0, 20.49]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2286, 0.3019, 0.0]
  rpy_deg: [0.0, 0.0, -167.11]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1979, 0.2926, 0.0]
  rpy_deg: [0.0, 0.0, 43.73]
  scale: 1.0
- class: gelatin_box
  xyz: [0.321, 0.3551, 0.0]
  rpy_deg: [0.0, 0.0, -107.14]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1195, 0.1362, 0.0]
  rpy_deg: [0.0, 0.0, 120.36]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2983, 0.1796, 0.0]
  rpy_deg: [0.0, 0.0, 175.15]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0948, 0.0518, 0.0]
  rpy_deg: [0.0, 0.0, 56.17]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0505, 0.3409, 0.0]
  rpy_deg: [0.0, 0.0, 170.1]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1226, 0.2988, 0.0]
  rpy_deg: [0.0, 0.0, 43.29]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3495, 0.3211, 0.0]
  rpy_deg: [0.0, 0.0, -167.93]
  scale: 0.9
- class: mug
  xyz: [-0.2581, 0.0776, 0.0]
  rpy_deg: [0.0, 0.0, -60.65]
  scale: 1.1
