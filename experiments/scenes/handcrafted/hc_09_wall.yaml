format: msdm-scene/1
name: hc_09_wall
objects:
- class: potted_meat_can
  xyz: [-0.135, 0.3448, 0.0]
  rpy_deg: [0.0, 0.0, 186.92]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2405, 0.2422, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.135, 0.2497, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0295, 0.2422, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: mug
  xyz: [0.2528, 0.2394, 0.0]
  rpy_deg: [0.0, 0.0, 67.14]
  scale: 1.0
