format: msdm-scene/1
name: hc_15_wall
objects:
- class: potted_meat_can
  xyz: [0.0612, 0.3415, 0.0]
  rpy_deg: [0.0, 0.0, 24.84]
  scale: 1.0
- class: wood_block
  xyz: [-0.0443, 0.2405, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0512, 0.2305, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1567, 0.238, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: mug
  xyz: [0.3364, 0.0693, 0.0]
  rpy_deg: [0.0, 0.0, 66.13]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2742, 0.3046, 0.0]
  rpy_deg: [0.0, 0.0, 251.76]
  scale: 1.0
