format: msdm-scene/1
name: random_1000039
objects:
- class: wood_block
  xyz: [0.0583, 0.092, 0.0]
  rpy_deg: [0.0, 0.0, -27.04]
  scale: 0.9
- class: pudding_box
  xyz: [0.1007, 0.2864, 0.0]
  rpy_deg: [0.0, 0.0, 161.4]
  scale: 0.9
