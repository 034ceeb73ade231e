format: msdm-scene/1
name: hc_00_wall
objects:
- class: tuna_fish_can
  xyz: [-0.0715, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 293.12]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1525, 0.267, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [-0.017, 0.257, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: pudding_box
  xyz: [0.16, 0.1064, 0.0]
  rpy_deg: [0.0, 0.0, 19.85]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1102, 0.2187, 0.0]
  rpy_deg: [0.0, 0.0, 54.02]
  scale: 1.0
