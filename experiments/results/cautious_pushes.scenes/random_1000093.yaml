format: msdm-scene/1
name: random_1000093
objects:
- class: chips_can
  xyz: [0.123, 0.0437, 0.0408]
  rpy_deg: [90.0, -0.01, -150.67]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2337, 0.2589, 0.0]
  rpy_deg: [0.0, 0.0, 112.58]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2664, 0.2874, 0.0]
  rpy_deg: [0.0, 0.0, 28.02]
  scale: 1.1
- class: mug
  xyz: [0.04, 0.3558, 0.0]
  rpy_deg: [0.0, 0.0, -136.85]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.3358, 0.201, 0.0]
  rpy_deg: [0.0, 0.0, 49.97]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2824, 0.0684, 0.0]
  rpy_deg: [0.0, 0.0, 8.65]
  scale: 1.1
- class: sugar_box
  xyz: [0.1272, 0.3126, 0.0]
  rpy_deg: [0.0, 0.0, 79.55]
  scale: 1.0
