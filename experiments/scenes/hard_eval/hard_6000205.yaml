format: msdm-scene/1
name: hard_6000205
objects:
- class: chips_can
  xyz: [-0.1176, 0.142, 0.0]
  rpy_deg: [0.0, 0.0, 93.2]
  scale: 1.1
- class: cracker_box
  xyz: [0.0453, 0.0932, 0.0]
  rpy_deg: [0.0, 0.0, -135.81]
  scale: 1.0
- class: cracker_box
  xyz: [0.2542, 0.1013, 0.0]
  rpy_deg: [0.0, 0.0, 46.9]
  scale: 1.1
- class: wood_block
  xyz: [-0.3238, 0.1343, 0.0]
  rpy_deg: [0.0, 0.0, 15.74]
  scale: 1.0
- class: master_chef_can
  xyz: [0.17, 0.2555, 0.0]
  rpy_deg: [0.0, 0.0, -115.35]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2406, 0.1416, 0.0]
  rpy_deg: [0.0, 0.0, 16.7]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3045, 0.2537, 0.0]
  rpy_deg: [0.0, 0.0, 173.5]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.3188, 0.3247, 0.0]
  rpy_deg: [0.0, 0.0, -35.65]
  scale: 1.0
- class: mug
  xyz: [-0.0627, 0.2627, 0.0]
  rpy_deg: [0.0, 0.0, 168.02]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0105, 0.3204, 0.0]
  rpy_deg: [0.0, 0.0, 10.49]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1486, 0.0509, 0.0]
  rpy_deg: [0.0, 0.0, 73.83]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1629, 0.3137, 0.0]
  rpy_deg: [0.0, 0.0, -147.29]
  scale: 1.0
- class: cracker_box
  xyz: [0.1305, 0.1148, 0.0]
  rpy_deg: [0.0, 0.0, -140.76]
  scale: 1.0
- class: mug
  xyz: [0.0871, 0.3243, 0.0]
  rpy_deg: [0.0, 0.0, -70.08]
  scale: 1.0
- class: sugar_box
  xyz: [0.3647, 0.0671, 0.0]
  rpy_deg: [0.0, 0.0, 168.46]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2829, 0.2556, 0.0]
  rpy_deg: [0.0, 0.0, 128.04]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2542, 0.3646, 0.0]
  rpy_deg: [0.0, -0.01, -94.59]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0514, 0.2332, 0.0]
  rpy_deg: [0.0, 0.0, -98.68]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3485, 0.3262, 0.0]
  rpy_deg: [0.0, 0.0, 28.76]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0013, 0.0523, 0.0]
  rpy_deg: [0.0, 0.0, 58.34]
  scale: 0.9
- class: sugar_box
  xyz: [0.2948, 0.1631, 0.0]
  rpy_deg: [0.0, 0.0, 71.65]
  scale: 0.9
