format: msdm-scene/1
name: hc_19_corner
objects:
- class: pudding_box
  xyz: [-0.3785, 0.341, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.3535, 0.2395, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.258, 0.2295, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: chips_can
  xyz: [0.0866, 0.2467, 0.0]
  rpy_deg: [0.0, 0.0, 4.89]
  scale: 1.0
