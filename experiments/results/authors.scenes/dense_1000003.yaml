format: msdm-scene/1
name: dense_1000003
objects:
- class: potted_meat_can
  xyz: [0.2877, 0.131, 0.0]
  rpy_deg: [0.0, 0.0, 28.91]
  scale: 1.1
- class: wood_block
  xyz: [-0.1442, 0.0659, 0.0]
  rpy_deg: [0.0, 0.0, 69.38]
  scale: 1.0
- class: wood_block
  xyz: [0.2354, 0.2725, 0.0]
  rpy_deg: [0.0, 0.0, -153.01]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2905, 0.1635, 0.0]
  rpy_deg: [0.0, 0.0, -28.68]
  scale: 0.9
- class: sugar_box
  xyz: [0.0732, 0.3593, 0.0]
  rpy_deg: [0.0, 0.0, 65.96]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0186, 0.2356, 0.0]
  rpy_deg: [0.0, 0.0, -172.84]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.275, 0.2686, 0.0]
  rpy_deg: [0.0, 0.0, 155.6]
  scale: 1.1
- class: wood_block
  xyz: [-0.184, 0.2118, 0.0]
  rpy_deg: [0.0, 0.0, 11.22]
  scale: 0.9
- class: chips_can
  xyz: [-0.3598, 0.0991, 0.0]
  rpy_deg: [0.0, 0.0, 31.52]
  scale: 0.9
- class: mug
  xyz: [0.0843, 0.0699, 0.0]
  rpy_deg: [0.0, 0.0, -67.44]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0191, 0.1412, 0.0]
  rpy_deg: [0.0, 0.0, -74.93]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.24, 0.0447, 0.0]
  rpy_deg: [0.0, 0.0, 166.63]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1807, 0.1143, 0.0]
  rpy_deg: [0.0, 0.0, -3.03]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2519, 0.0637, 0.0]
  rpy_deg: [0.0, -0.01, 138.5]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1684, 0.3199, 0.0]
  rpy_deg: [0.0, 0.0, -18.79]
  scale: 0.9
- class: pudding_box
  xyz: [0.0708, 0.278, 0.0]
  rpy_deg: [0.0, 0.0, 127.54]
  scale: 0.9
- class: chips_can
  xyz: [0.3198, 0.346, 0.0]
  rpy_deg: [0.0, 0.0, 5.78]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0645, 0.3487, 0.0]
  rpy_deg: [0.0, 0.0, -41.02]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.122, 0.1934, 0.0]
  rpy_deg: [0.0, 0.0, 14.37]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2892, 0.3566, 0.0]
  rpy_deg: [0.0, 0.0, -106.71]
  scale: 1.1
- class: chips_can
  xyz: [0.3359, 0.0471, 0.0]
  rpy_deg: [0.0, 0.0, 157.04]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0981, 0.1511, 0.0]
  rpy_deg: [0.0, -0.01, 97.86]
  scale: 0.9
- class: chips_can
  xyz: [-0.3556, 0.306, 0.0]
  rpy_deg: [0.0, 0.0, -35.35]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3396, 0.2693, 0.0]
  rpy_deg: [0.0, 0.0, 74.88]
  scale: 1.0
