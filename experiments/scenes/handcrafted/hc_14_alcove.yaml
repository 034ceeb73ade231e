format: msdm-scene/1
name: hc_14_alcove
objects:
- class: pudding_box
  xyz: [-0.0958, 0.342, 0.0]
  rpy_deg: [0.0, 0.0, 321.78]
  scale: 1.0
- class: wood_block
  xyz: [-0.1503, 0.2414, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0513, 0.2389, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1966, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.005, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: sugar_box
  xyz: [0.3041, 0.115, 0.0]
  rpy_deg: [0.0, 0.0, 100.67]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.011, 0.1308, 0.0]
  rpy_deg: [0.0, 0.0, 274.03]
  scale: 1.0
