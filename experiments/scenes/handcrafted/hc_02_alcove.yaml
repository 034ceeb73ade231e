format: msdm-scene/1
name: hc_02_alcove
objects:
- class: potted_meat_can
  xyz: [0.0114, 0.3447, 0.0]
  rpy_deg: [0.0, 0.0, 132.86]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0431, 0.2419, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0624, 0.2494, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.0876, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.117, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: pudding_box
  xyz: [0.122, 0.149, 0.0]
  rpy_deg: [0.0, 0.0, 244.77]
  scale: 1.0
