format: msdm-scene/1
name: random_1000058
objects:
- class: gelatin_box
  xyz: [0.2566, 0.2877, 0.0]
  rpy_deg: [0.0, 0.0, -157.15]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1179, 0.2176, 0.0]
  rpy_deg: [0.0, 0.0, -150.9]
  scale: 0.9
