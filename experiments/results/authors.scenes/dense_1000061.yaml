format: msdm-scene/1
name: dense_1000061
objects:
- class: chips_can
  xyz: [0.3497, 0.311, 0.0]
  rpy_deg: [0.0, 0.0, -128.39]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1327, 0.1713, 0.0]
  rpy_deg: [0.0, 0.0, 69.12]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1664, 0.0771, 0.0]
  rpy_deg: [0.0, 0.0, -104.17]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1026, 0.2929, 0.0]
  rpy_deg: [0.0, 0.0, 18.98]
  scale: 0.9
- class: pudding_box
  xyz: [0.1613, 0.1707, 0.0]
  rpy_deg: [0.0, 0.0, 56.01]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0426, 0.3238, 0.0]
  rpy_deg: [0.0, 0.0, -168.42]
  scale: 0.9
- class: wood_block
  xyz: [-0.204, 0.2996, 0.0]
  rpy_deg: [0.0, 0.0, -25.65]
  scale: 0.9
- class: pudding_box
  xyz: [0.0655, 0.3268, 0.0]
  rpy_deg: [0.0, 0.0, 177.78]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3173, 0.1937, 0.0]
  rpy_deg: [0.0, 0.0, -144.68]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2341, 0.3174, 0.0]
  rpy_deg: [0.0, 0.01, -89.94]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2843, 0.0751, 0.0]
  rpy_deg: [0.0, 0.0, 127.44]
  scale: 1.1
- class: sugar_box
  xyz: [0.2408, 0.0693, 0.0]
  rpy_deg: [0.0, -0.01, 32.47]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3256, 0.1407, 0.0]
  rpy_deg: [0.0, 0.0, 159.75]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.003, 0.0784, 0.0]
  rpy_deg: [0.0, 0.0, -36.3]
  scale: 1.0
- class: sugar_box
  xyz: [0.2221, 0.2241, 0.0]
  rpy_deg: [0.0, 0.0, -67.14]
  scale: 1.1
- class: mug
  xyz: [0.0371, 0.1674, 0.0]
  rpy_deg: [0.0, 0.0, -32.22]
  scale: 1.1
- class: chips_can
  xyz: [-0.1492, 0.0431, 0.0]
  rpy_deg: [0.0, 0.0, 6.08]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3263, 0.3236, 0.0]
  rpy_deg: [0.0, 0.0, 117.01]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2357, 0.224, 0.0]
  rpy_deg: [0.0, 0.0, -50.96]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2066, 0.1381, 0.0]
  rpy_deg: [0.0, 0.0, -112.57]
  scale: 1.0
- class: wood_block
  xyz: [-0.0844, 0.1058, 0.0]
  rpy_deg: [0.0, 0.0, 47.2]
  scale: 0.9
- class: chips_can
  xyz: [0.1339, 0.2788, 0.0]
  rpy_deg: [0.0, 0.0, -10.59]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.002, 0.2534, 0.0]
  rpy_deg: [0.0, 0.0, 101.9]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2337, 0.3697, 0.0]
  rpy_deg: [0.0, 0.0, 104.64]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0853, 0.0431, 0.0]
  rpy_deg: [0.0, 0.0, -63.05]
  scale: 1.1
