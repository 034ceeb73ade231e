format: msdm-scene/1
name: random_1000023
objects:
- class: bleach_cleanser
  xyz: [-0.2516, 0.1375, 0.0]
  rpy_deg: [0.0, 0.0, 76.12]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.305, 0.3285, 0.0]
  rpy_deg: [0.0, 0.0, -166.9]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2228, 0.0428, 0.0]
  rpy_deg: [0.0, 0.0, -140.51]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3278, 0.1513, 0.0]
  rpy_deg: [0.0, 0.0, -122.08]
  scale: 1.0
- class: chips_can
  xyz: [0.1162, 0.1771, 0.0]
  rpy_deg: [0.0, 0.0, -76.81]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3621, 0.1966, 0.0]
  rpy_deg: [0.0, 0.0, 7.33]
  scale: 1.0
- class: chips_can
  xyz: [0.0149, 0.0579, 0.0]
  rpy_deg: [0.0, 0.0, 6.45]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0889, 0.0723, 0.0]
  rpy_deg: [0.0, 0.0, 122.23]
  scale: 1.0
- class: pudding_box
  xyz: [0.2806, 0.0815, 0.0]
  rpy_deg: [0.0, -0.01, -127.96]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0527, 0.3097, 0.0]
  rpy_deg: [0.0, 0.0, -61.97]
  scale: 1.1
