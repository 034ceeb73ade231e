format: msdm-scene/1
name: hc_03_wall
objects:
- class: gelatin_box
  xyz: [-0.0519, 0.3655, 0.0]
  rpy_deg: [0.0, 0.0, 114.74]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1474, 0.2785, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.0519, 0.2885, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0436, 0.2785, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0435, 0.1618, 0.0]
  rpy_deg: [0.0, 0.0, 38.5]
  scale: 1.0
- class: chips_can
  xyz: [0.2879, 0.0951, 0.0]
  rpy_deg: [0.0, 0.0, 133.7]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1508, 0.055, 0.0]
  rpy_deg: [0.0, 0.0, 65.36]
  scale: 1.0
- class: chips_can
  xyz: [0.0751, 0.1169, 0.0]
  rpy_deg: [0.0, 0.0, 48.24]
  scale: 1.0
