format: msdm-scene/1
name: random_1000091
objects:
- class: pudding_box
  xyz: [0.241, 0.1587, 0.0]
  rpy_deg: [0.0, 0.0, 90.14]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1431, 0.103, 0.0]
  rpy_deg: [0.0, 0.0, -150.93]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1349, 0.325, 0.0]
  rpy_deg: [0.0, 0.0, -11.07]
  scale: 1.1
- class: cracker_box
  xyz: [0.0287, 0.2285, 0.0]
  rpy_deg: [0.0, 0.0, -117.93]
  scale: 1.0
- class: master_chef_can
  xyz: [0.305, 0.0578, 0.0]
  rpy_deg: [0.0, 0.0, -17.39]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2026, 0.2664, 0.0]
  rpy_deg: [0.0, 0.0, 59.49]
  scale: 1.0
- class: wood_block
  xyz: [-0.3525, 0.0712, 0.0]
  rpy_deg: [0.0, 0.0, -6.45]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2538, 0.1092, 0.0]
  rpy_deg: [0.0, -0.01, -44.43]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2742, 0.2808, 0.0]
  rpy_deg: [0.0, 0.0, 50.79]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1441, 0.3267, 0.0]
  rpy_deg: [0.0, 0.0, 59.48]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0659, 0.079, 0.0]
  rpy_deg: [0.0, 0.0, -3.79]
  scale: 0.9
- class: wood_block
  xyz: [-0.3298, 0.2832, 0.0]
  rpy_deg: [0.0, 0.0, -18.29]
  scale: 1.1
