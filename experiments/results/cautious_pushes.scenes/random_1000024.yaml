format: msdm-scene/1
name: random_1000024
objects:
- class: potted_meat_can
  xyz: [0.2012, 0.0966, 0.0]
  rpy_deg: [0.0, -0.01, 84.78]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0085, 0.1455, 0.0]
  rpy_deg: [0.0, 0.0, -23.5]
  scale: 1.1
