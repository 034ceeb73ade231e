format: msdm-scene/1
name: random_1000089
objects:
- class: cracker_box
  xyz: [0.1146, 0.12, 0.0]
  rpy_deg: [0.0, 0.0, 100.72]
  scale: 0.9
- class: chips_can
  xyz: [-0.0425, 0.0557, 0.0]
  rpy_deg: [0.0, 0.0, -60.99]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2114, 0.1078, 0.0]
  rpy_deg: [0.0, 0.0, 83.48]
  scale: 1.0
