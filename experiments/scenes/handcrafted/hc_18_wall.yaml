format: msdm-scene/1
name: hc_18_wall
objects:
- class: pudding_box
  xyz: [-0.0337, 0.3397, 0.0]
  rpy_deg: [0.0, 0.0, 184.97]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1292, 0.2244, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0028, 0.2269, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [0.0983, 0.2369, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: mug
  xyz: [-0.2026, 0.0815, 0.0]
  rpy_deg: [0.0, 0.0, 30.79]
  scale: 1.0
- class: chips_can
  xyz: [-0.0863, 0.1039, 0.0]
  rpy_deg: [0.0, 0.0, 125.59]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3354, 0.2786, 0.0]
  rpy_deg: [0.0, 0.0, 232.73]
  scale: 1.0
