format: msdm-scene/1
name: hc_04_corner
objects:
- class: gelatin_box
  xyz: [0.382, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [0.2645, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [0.3535, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2245, 0.155, 0.0]
  rpy_deg: [0.0, 0.0, 82.99]
  scale: 1.0
