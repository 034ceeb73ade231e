format: msdm-scene/1
name: dense_1000088
objects:
- class: sugar_box
  xyz: [0.142, 0.2126, 0.0]
  rpy_deg: [0.0, 0.0, 60.03]
  scale: 1.0
- class: mug
  xyz: [0.0664, 0.2668, 0.0]
  rpy_deg: [0.0, 0.0, 112.27]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1365, 0.1314, 0.0]
  rpy_deg: [-0.01, -0.01, 97.02]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2007, 0.2295, 0.0]
  rpy_deg: [0.0, 0.0, -53.77]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1444, 0.3173, 0.0]
  rpy_deg: [0.0, 0.0, -135.26]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3392, 0.1451, 0.0]
  rpy_deg: [0.0, 0.0, -142.63]
  scale: 1.0
- class: chips_can
  xyz: [-0.0744, 0.1876, 0.0]
  rpy_deg: [0.0, 0.0, -83.11]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.3227, 0.0634, 0.0]
  rpy_deg: [0.0, 0.0, 22.35]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3061, 0.1719, 0.0]
  rpy_deg: [0.0, 0.0, 27.06]
  scale: 1.1
- class: mug
  xyz: [0.2206, 0.1093, 0.0]
  rpy_deg: [0.0, 0.0, -129.74]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0899, 0.0776, 0.0]
  rpy_deg: [0.0, 0.0, 102.34]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1314, 0.3223, 0.0]
  rpy_deg: [0.0, 0.0, 60.89]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0555, 0.1369, 0.0]
  rpy_deg: [0.0, 0.0, -95.3]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1267, 0.0693, 0.0]
  rpy_deg: [0.0, 0.0, 179.7]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2465, 0.1247, 0.0]
  rpy_deg: [0.0, 0.0, -13.37]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2964, 0.3101, 0.0]
  rpy_deg: [0.0, 0.0, -71.09]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0009, 0.0497, 0.0]
  rpy_deg: [0.0, 0.0, -98.64]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.306, 0.327, 0.0]
  rpy_deg: [0.0, 0.0, -98.16]
  scale: 1.1
- class: wood_block
  xyz: [-0.0491, 0.2749, 0.0]
  rpy_deg: [0.0, 0.0, -27.57]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1894, 0.3418, 0.0]
  rpy_deg: [0.01, 0.0, -134.28]
  scale: 1.0
- class: sugar_box
  xyz: [-0.327, 0.0707, 0.0]
  rpy_deg: [0.0, -0.01, -101.94]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1485, 0.1456, 0.0]
  rpy_deg: [0.0, 0.0, 47.64]
  scale: 1.0
- class: mug
  xyz: [-0.1794, 0.0541, 0.0]
  rpy_deg: [0.0, 0.0, 105.28]
  scale: 0.9
- class: sugar_box
  xyz: [0.2508, 0.2608, 0.0]
  rpy_deg: [0.0, 0.0, 43.6]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0232, 0.1943, 0.0]
  rpy_deg: [0.0, 0.0, 20.43]
  scale: 0.9
