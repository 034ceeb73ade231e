format: msdm-scene/1
name: hard_7000000
objects:
- class: mug
  xyz: [-0.0516, 0.2564, 0.0]
  rpy_deg: [0.0, 0.0, -65.49]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3293, 0.3249, 0.0]
  rpy_deg: [0.0, 0.0, 123.37]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2141, 0.0888, 0.0]
  rpy_deg: [0.0, 0.0, -131.75]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2236, 0.1205, 0.0]
  rpy_deg: [0.0, 0.0, 132.96]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2337, 0.2705, 0.0]
  rpy_deg: [0.0, 0.0, 109.42]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0568, 0.1089, 0.0]
  rpy_deg: [0.0, 0.0, -110.33]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0356, 0.2969, 0.0]
  rpy_deg: [0.0, 0.0, -144.58]
  scale: 1.1
- class: mug
  xyz: [0.3412, 0.2998, 0.0]
  rpy_deg: [0.0, 0.0, 41.49]
  scale: 0.9
- class: sugar_box
  xyz: [0.1159, 0.1171, 0.0]
  rpy_deg: [0.0, 0.0, -30.04]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.18, 0.0503, 0.0]
  rpy_deg: [0.0, 0.0, 112.65]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3602, 0.1047, 0.0]
  rpy_deg: [0.0, 0.0, -7.05]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.239, 0.2838, 0.0]
  rpy_deg: [0.0, 0.0, 44.01]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.3308, 0.1241, 0.0]
  rpy_deg: [0.0, 0.0, -29.85]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1137, 0.356, 0.0]
  rpy_deg: [0.0, 0.0, 179.13]
  scale: 0.9
- class: sugar_box
  xyz: [0.0654, 0.0414, 0.0]
  rpy_deg: [0.0, 0.0, -84.48]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0421, 0.1462, 0.0]
  rpy_deg: [0.0, 0.0, -128.21]
  scale: 1.0
- class: master_chef_can
  xyz: [0.1354, 0.2994, 0.0]
  rpy_deg: [0.0, 0.0, 128.86]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1299, 0.2379, 0.0]
  rpy_deg: [0.0, 0.0, -112.09]
  scale: 1.1
- class: pudding_box
  xyz: [0.2513, 0.3382, 0.0]
  rpy_deg: [0.0, 0.0, 74.22]
  scale: 0.9
- class: chips_can
  xyz: [-0.2913, 0.0514, 0.0]
  rpy_deg: [0.0, 0.0, -147.13]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3265, 0.2388, 0.0]
  rpy_deg: [0.0, 0.0, 64.14]
  scale: 1.0
- class: sugar_box
  xyz: [0.2073, 0.1717, 0.0]
  rpy_deg: [0.0, 0.0, -97.15]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2923, 0.374, 0.0]
  rpy_deg: [0.0, -0.01, -93.83]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0604, 0.3778, 0.0]
  rpy_deg: [0.0, 0.0, -88.59]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0475, 0.3449, 0.0]
  rpy_deg: [0.0, 0.0, 14.9]
  scale: 0.9
