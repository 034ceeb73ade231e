format: msdm-scene/1
name: random_1000010
objects:
- class: pudding_box
  xyz: [0.0042, 0.2501, 0.0]
  rpy_deg: [0.0, 0.0, -101.9]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1924, 0.127, 0.0]
  rpy_deg: [0.0, 0.0, 8.39]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0516, 0.1296, 0.0]
  rpy_deg: [0.0, 0.0, 103.93]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0921, 0.323, 0.0]
  rpy_deg: [0.0, 0.0, -126.03]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3224, 0.275, 0.0]
  rpy_deg: [0.0, 0.0, -22.46]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1585, 0.1627, 0.0]
  rpy_deg: [0.0, 0.0, 20.54]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0408, 0.1757, 0.0]
  rpy_deg: [0.0, 0.0, -168.53]
  scale: 0.9
- class: chips_can
  xyz: [0.3214, 0.3046, 0.0374]
  rpy_deg: [90.0, 0.0, -1.02]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2294, 0.1626, 0.0]
  rpy_deg: [0.0, 0.0, 20.82]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1965, 0.3325, 0.0]
  rpy_deg: [0.0, 0.0, -135.14]
  scale: 1.0
- class: pudding_box
  xyz: [0.1967, 0.2453, 0.0]
  rpy_deg: [0.0, 0.0, 172.08]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0462, 0.0664, 0.0]
  rpy_deg: [0.0, 0.0, 80.38]
  scale: 1.1
- class: mug
  xyz: [-0.1026, 0.0499, 0.0]
  rpy_deg: [0.0, 0.0, 152.8]
  scale: 1.1
