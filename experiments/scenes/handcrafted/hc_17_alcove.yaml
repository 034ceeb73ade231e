format: msdm-scene/1
name: hc_17_alcove
objects:
- class: potted_meat_can
  xyz: [0.0725, 0.3432, 0.0]
  rpy_deg: [0.0, 0.0, 167.46]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0895, 0.2565, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.0725, 0.2565, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.2345, 0.2565, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0154, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [0.154, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3069, 0.2153, 0.0]
  rpy_deg: [0.0, 0.0, 40.48]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1462, 0.1775, 0.0]
  rpy_deg: [0.0, 0.0, 324.85]
  scale: 1.0
