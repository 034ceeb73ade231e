format: msdm-scene/1
name: hc_25_corner
objects:
- class: pudding_box
  xyz: [-0.3785, 0.341, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.347, 0.2295, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.2515, 0.2395, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: pudding_box
  xyz: [0.0884, 0.3427, 0.0]
  rpy_deg: [0.0, 0.0, 249.4]
  scale: 1.0
- class: sugar_box
  xyz: [0.0182, 0.2337, 0.0]
  rpy_deg: [0.0, 0.0, 63.98]
  scale: 1.0
