format: msdm-scene/1
name: hard_7000065
objects:
- class: sugar_box
  xyz: [0.2741, 0.0981, 0.0]
  rpy_deg: [0.0, 0.0, 31.17]
  scale: 1.1
- class: gelatin_box
  xyz: [0.185, 0.2579, 0.0]
  rpy_deg: [0.0, 0.0, -11.11]
  scale: 1.0
- class: mug
  xyz: [0.0358, 0.2513, 0.0]
  rpy_deg: [0.0, 0.0, 160.79]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3351, 0.3267, 0.0]
  rpy_deg: [0.0, 0.0, -51.17]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2155, 0.0788, 0.0]
  rpy_deg: [0.0, 0.0, -160.01]
  scale: 1.1
- class: sugar_box
  xyz: [0.0933, 0.0648, 0.0]
  rpy_deg: [0.0, 0.0, -81.57]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3525, 0.2725, 0.0]
  rpy_deg: [0.0, 0.0, 24.08]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1423, 0.3115, 0.0]
  rpy_deg: [0.0, 0.0, 169.28]
  scale: 1.0
- class: mug
  xyz: [-0.0199, 0.3186, 0.0]
  rpy_deg: [0.0, 0.0, 100.25]
  scale: 0.9
- class: sugar_box
  xyz: [0.0799, 0.1396, 0.0]
  rpy_deg: [0.0, 0.0, 93.12]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.272, 0.3251, 0.0]
  rpy_deg: [0.0, 0.0, -99.11]
  scale: 1.0
- class: cracker_box
  xyz: [0.1716, 0.1057, 0.0]
  rpy_deg: [0.0, 0.0, 12.09]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0575, 0.0815, 0.0]
  rpy_deg: [0.0, 0.0, 41.78]
  scale: 0.9
- class: wood_block
  xyz: [-0.3392, 0.1387, 0.0]
  rpy_deg: [0.0, 0.0, -94.54]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2618, 0.2514, 0.0]
  rpy_deg: [0.0, 0.0, 72.11]
  scale: 1.0
- class: chips_can
  xyz: [0.3385, 0.1505, 0.0]
  rpy_deg: [0.0, 0.0, -8.35]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0964, 0.3146, 0.0]
  rpy_deg: [0.0, 0.0, -167.02]
  scale: 1.1
- class: chips_can
  xyz: [0.3561, 0.0434, 0.0]
  rpy_deg: [0.0, 0.0, 2.86]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1491, 0.1154, 0.0]
  rpy_deg: [0.0, 0.0, -170.6]
  scale: 1.1
- class: mug
  xyz: [-0.249, 0.3507, 0.0]
  rpy_deg: [0.0, 0.0, 147.97]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2868, 0.2438, 0.0]
  rpy_deg: [0.0, 0.0, 107.98]
  scale: 0.9
- class: sugar_box
  xyz: [0.0123, 0.1204, 0.0]
  rpy_deg: [0.0, 0.0, 22.17]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0717, 0.2396, 0.0]
  rpy_deg: [0.0, 0.0, -68.0]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.353, 0.3504, 0.0]
  rpy_deg: [0.0, 0.0, 3.93]
  scale: 1.0
