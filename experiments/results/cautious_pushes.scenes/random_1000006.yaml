format: msdm-scene/1
name: random_1000006
objects:
- class: bleach_cleanser
  xyz: [0.2342, 0.2269, 0.0]
  rpy_deg: [0.0, 0.0, -134.29]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0695, 0.3195, 0.0]
  rpy_deg: [0.0, 0.0, 70.63]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2547, 0.2212, 0.0]
  rpy_deg: [0.0, 0.0, 38.17]
  scale: 1.0
- class: wood_block
  xyz: [-0.1463, 0.1837, 0.0]
  rpy_deg: [0.0, 0.0, -7.25]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3215, 0.1749, 0.0]
  rpy_deg: [0.0, 0.0, 151.59]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0918, 0.2654, 0.0]
  rpy_deg: [0.0, 0.0, -175.55]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0608, 0.1223, 0.0]
  rpy_deg: [0.0, 0.0, -84.05]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2541, 0.0541, 0.0]
  rpy_deg: [0.0, 0.0, 173.28]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0674, 0.3496, 0.0]
  rpy_deg: [0.0, 0.0, -175.81]
  scale: 0.9
- class: sugar_box
  xyz: [0.0103, 0.2166, 0.0171]
  rpy_deg: [-176.28, 89.99, 179.21]
  scale: 0.9
- class: chips_can
  xyz: [0.2909, 0.3454, 0.0]
  rpy_deg: [0.0, 0.0, -160.4]
  scale: 1.0
- class: pudding_box
  xyz: [-0.16, 0.3321, 0.0]
  rpy_deg: [0.0, 0.0, 3.51]
  scale: 1.0
