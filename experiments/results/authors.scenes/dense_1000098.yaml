format: msdm-scene/1
name: dense_1000098
objects:
- class: tomato_soup_can
  xyz: [-0.28, 0.126, 0.0]
  rpy_deg: [0.0, 0.0, 52.39]
  scale: 0.9
- class: mug
  xyz: [0.07, 0.1988, 0.0]
  rpy_deg: [0.0, 0.0, -172.76]
  scale: 0.9
- class: master_chef_can
  xyz: [0.3162, 0.1929, 0.0]
  rpy_deg: [0.0, 0.0, 62.69]
  scale: 0.9
- class: mug
  xyz: [0.0473, 0.0719, 0.0]
  rpy_deg: [0.0, 0.0, -114.6]
  scale: 1.1
- class: mug
  xyz: [-0.2503, 0.2033, 0.0]
  rpy_deg: [0.0, 0.0, 97.04]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1025, 0.0763, 0.0]
  rpy_deg: [0.0, 0.0, 135.89]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2488, 0.3148, 0.0]
  rpy_deg: [0.0, 0.01, -139.08]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2239, 0.3261, 0.0]
  rpy_deg: [0.0, 0.0, 2.11]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1715, 0.1686, 0.0]
  rpy_deg: [0.0, 0.0, -170.61]
  scale: 1.0
- class: chips_can
  xyz: [-0.0603, 0.2998, 0.0]
  rpy_deg: [0.0, 0.0, -60.15]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1082, 0.3247, 0.0]
  rpy_deg: [0.0, 0.0, 36.64]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.208, 0.058, 0.0]
  rpy_deg: [0.0, 0.0, -175.28]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0533, 0.2044, 0.0]
  rpy_deg: [0.0, 0.0, -62.71]
  scale: 0.9
- class: wood_block
  xyz: [-0.327, 0.2668, 0.0]
  rpy_deg: [0.0, 0.0, 90.62]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3428, 0.3527, 0.0]
  rpy_deg: [0.0, 0.0, 129.78]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1024, 0.1093, 0.0]
  rpy_deg: [0.0, 0.0, -150.08]
  scale: 0.9
- class: pudding_box
  xyz: [-0.053, 0.3672, 0.0]
  rpy_deg: [0.0, 0.0, -95.47]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2767, 0.0452, 0.0]
  rpy_deg: [0.0, 0.0, -99.8]
  scale: 1.1
- class: cracker_box
  xyz: [0.1689, 0.1986, 0.0]
  rpy_deg: [0.0, 0.0, -25.82]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1659, 0.3125, 0.0]
  rpy_deg: [0.0, 0.0, 37.13]
  scale: 1.1
- class: chips_can
  xyz: [-0.01, 0.1432, 0.0]
  rpy_deg: [0.0, 0.0, 15.36]
  scale: 1.0
- class: chips_can
  xyz: [-0.3495, 0.1365, 0.0]
  rpy_deg: [0.0, 0.0, -49.25]
  scale: 0.9
- class: master_chef_can
  xyz: [0.3343, 0.3369, 0.0]
  rpy_deg: [0.0, 0.0, -159.86]
  scale: 1.1
- class: pudding_box
  xyz: [0.3657, 0.0686, 0.0]
  rpy_deg: [0.0, 0.0, -8.64]
  scale: 1.1
