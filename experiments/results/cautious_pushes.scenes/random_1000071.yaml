format: msdm-scene/1
name: random_1000071
objects:
- class: gelatin_box
  xyz: [0.2665, 0.3519, 0.0]
  rpy_deg: [0.0, 0.0, -140.27]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3228, 0.1834, 0.0]
  rpy_deg: [0.0, 0.0, 139.4]
  scale: 1.0
