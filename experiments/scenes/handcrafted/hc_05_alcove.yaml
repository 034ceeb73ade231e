format: msdm-scene/1
name: hc_05_alcove
objects:
- class: pudding_box
  xyz: [0.0582, 0.3454, 0.0]
  rpy_deg: [0.0, 0.0, 46.31]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1038, 0.2582, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.0282, 0.2557, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.1902, 0.2557, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.0402, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [0.1565, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1974, 0.265, 0.0]
  rpy_deg: [0.0, 0.0, 169.45]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.0593, 0.1547, 0.0]
  rpy_deg: [0.0, 0.0, 22.99]
  scale: 1.0
- class: sugar_box
  xyz: [-0.139, 0.1667, 0.0]
  rpy_deg: [0.0, 0.0, 194.51]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3073, 0.0538, 0.0]
  rpy_deg: [0.0, 0.0, 298.2]
  scale: 1.0
