format: msdm-scene/1
name: hc_12_wall
objects:
- class: pudding_box
  xyz: [-0.0169, 0.3404, 0.0]
  rpy_deg: [0.0, 0.0, 326.92]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1224, 0.2407, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0134, 0.2407, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0921, 0.2332, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: chips_can
  xyz: [0.0113, 0.1226, 0.0]
  rpy_deg: [0.0, 0.0, 17.85]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.11, 0.0546, 0.0]
  rpy_deg: [0.0, 0.0, 278.14]
  scale: 1.0
- class: sugar_box
  xyz: [0.2125, 0.0562, 0.0]
  rpy_deg: [0.0, 0.0, 189.42]
  scale: 1.0
