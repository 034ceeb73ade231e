format: msdm-scene/1
name: hc_06_wall
objects:
- class: tomato_soup_can
  xyz: [-0.0509, 0.3631, 0.0]
  rpy_deg: [0.0, 0.0, 206.91]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1019, 0.2912, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0301, 0.2937, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: pudding_box
  xyz: [0.2243, 0.2636, 0.0]
  rpy_deg: [0.0, 0.0, 147.57]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3101, 0.0593, 0.0]
  rpy_deg: [0.0, 0.0, 289.06]
  scale: 1.0
