format: msdm-scene/1
name: hc_01_corner
objects:
- class: tuna_fish_can
  xyz: [0.3535, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.155, 0.277, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.317, 0.277, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: mug
  xyz: [0.0575, 0.0782, 0.0]
  rpy_deg: [0.0, 0.0, 155.93]
  scale: 1.0
