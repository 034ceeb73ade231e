format: msdm-scene/1
name: random_1000069
objects:
- class: cracker_box
  xyz: [-0.1958, 0.3116, 0.0]
  rpy_deg: [0.0, 0.0, 1.54]
  scale: 1.0
- class: pudding_box
  xyz: [0.1828, 0.2734, 0.0]
  rpy_deg: [0.0, 0.0, -21.6]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0241, 0.2987, 0.0]
  rpy_deg: [0.0, 0.0, 166.96]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.069, 0.0737, 0.0275]
  rpy_deg: [-179.12, 89.99, 178.45]
  scale: 1.1
- class: pudding_box
  xyz: [0.0394, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, 150.27]
  scale: 0.9
- class: cracker_box
  xyz: [0.2787, 0.2015, 0.0]
  rpy_deg: [0.0, 0.0, -115.04]
  scale: 0.9
- class: wood_block
  xyz: [-0.0675, 0.0515, 0.0]
  rpy_deg: [0.0, 0.0, 76.38]
  scale: 0.9
