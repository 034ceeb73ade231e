format: msdm-scene/1
name: random_1000032
objects:
- class: cracker_box
  xyz: [-0.0784, 0.1053, 0.0]
  rpy_deg: [0.0, 0.0, 91.45]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0962, 0.3377, 0.0]
  rpy_deg: [0.0, 0.0, 41.9]
  scale: 1.0
- class: pudding_box
  xyz: [0.2508, 0.3043, 0.0]
  rpy_deg: [0.0, 0.0, 110.09]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1339, 0.244, 0.0]
  rpy_deg: [0.0, 0.0, 94.52]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2559, 0.1073, 0.0]
  rpy_deg: [0.0, 0.0, -102.62]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3329, 0.2402, 0.0]
  rpy_deg: [0.0, 0.0, -85.97]
  scale: 1.1
- class: mug
  xyz: [0.1288, 0.0923, 0.0]
  rpy_deg: [0.0, 0.0, 146.01]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3161, 0.3266, 0.0]
  rpy_deg: [0.0, 0.0, -131.49]
  scale: 1.1
- class: cracker_box
  xyz: [-0.3463, 0.1872, 0.0]
  rpy_deg: [0.0, 0.0, -18.57]
  scale: 0.9
- class: chips_can
  xyz: [0.0196, 0.2943, 0.0]
  rpy_deg: [0.0, 0.0, -81.61]
  scale: 0.9
