format: msdm-scene/1
name: hard_7000079
objects:
- class: cracker_box
  xyz: [0.2952, 0.1007, 0.0]
  rpy_deg: [0.0, 0.0, 163.01]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2287, 0.2581, 0.0]
  rpy_deg: [0.0, 0.0, -93.97]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1379, 0.3061, 0.0]
  rpy_deg: [0.0, 0.0, -2.37]
  scale: 1.1
- class: chips_can
  xyz: [0.1905, 0.0861, 0.0]
  rpy_deg: [0.0, 0.0, 99.98]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1799, 0.248, 0.0]
  rpy_deg: [0.0, 0.0, -159.82]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0045, 0.3238, 0.0]
  rpy_deg: [0.0, 0.0, 146.47]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0506, 0.1136, 0.0]
  rpy_deg: [0.0, 0.0, 25.67]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0867, 0.2558, 0.0]
  rpy_deg: [0.0, 0.0, -78.94]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1983, 0.0927, 0.0]
  rpy_deg: [0.0, 0.0, -47.59]
  scale: 1.1
- class: sugar_box
  xyz: [0.1536, 0.1601, 0.0]
  rpy_deg: [0.0, -0.01, -88.86]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3196, 0.1488, 0.0]
  rpy_deg: [0.0, 0.0, 88.03]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2528, 0.2945, 0.0]
  rpy_deg: [0.0, 0.0, -46.19]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3411, 0.3135, 0.0]
  rpy_deg: [0.0, 0.0, 87.44]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0604, 0.1141, 0.0]
  rpy_deg: [0.0, 0.0, -133.99]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1175, 0.3488, 0.0]
  rpy_deg: [0.0, 0.0, 48.93]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3541, 0.3457, 0.0]
  rpy_deg: [0.0, 0.0, -40.68]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3488, 0.2409, 0.0]
  rpy_deg: [0.0, 0.0, 12.03]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3488, 0.244, 0.0]
  rpy_deg: [0.0, 0.0, 45.84]
  scale: 1.0
- class: wood_block
  xyz: [-0.3383, 0.0623, 0.0]
  rpy_deg: [0.0, 0.0, 90.92]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0678, 0.3448, 0.0]
  rpy_deg: [0.0, 0.0, 157.69]
  scale: 0.9
- class: chips_can
  xyz: [-0.1197, 0.0428, 0.0]
  rpy_deg: [0.0, 0.0, -135.97]
  scale: 0.9
- class: pudding_box
  xyz: [-0.022, 0.2502, 0.0]
  rpy_deg: [0.0, 0.0, -113.78]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2193, 0.3388, 0.0]
  rpy_deg: [0.0, -0.01, -107.33]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3512, 0.3517, 0.0]
  rpy_deg: [0.0, 0.0, 88.57]
  scale: 1.0
