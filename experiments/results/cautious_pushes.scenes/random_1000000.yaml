format: msdm-scene/1
name: random_1000000
objects:
- class: sugar_box
  xyz: [0.1503, 0.0564, 0.0]
  rpy_deg: [0.0, 0.0, 67.55]
  scale: 1.0
- class: wood_block
  xyz: [0.1958, 0.1761, 0.0]
  rpy_deg: [0.0, 0.0, 80.91]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0239, 0.1344, 0.0]
  rpy_deg: [0.0, 0.0, -0.46]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.11, 0.0927, 0.0]
  rpy_deg: [0.0, 0.0, -173.8]
  scale: 1.1
- class: cracker_box
  xyz: [0.2554, 0.2938, 0.0]
  rpy_deg: [0.0, 0.0, -62.76]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.292, 0.1679, 0.0]
  rpy_deg: [0.0, 0.0, -0.05]
  scale: 1.1
- class: chips_can
  xyz: [-0.2345, 0.34, 0.0]
  rpy_deg: [0.0, 0.0, 132.71]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0334, 0.2469, 0.0]
  rpy_deg: [0.0, 0.0, -162.08]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1097, 0.2994, 0.0]
  rpy_deg: [0.0, 0.0, 176.72]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1004, 0.2009, 0.0]
  rpy_deg: [0.0, 0.0, 33.14]
  scale: 0.9
- class: master_chef_can
  xyz: [0.327, 0.0662, 0.0]
  rpy_deg: [0.0, 0.0, -44.26]
  scale: 0.9
