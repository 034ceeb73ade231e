format: msdm-scene/1
name: hc_16_corner
objects:
- class: pudding_box
  xyz: [-0.3785, 0.341, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.3435, 0.242, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [-0.208, 0.232, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0942, 0.3298, 0.0]
  rpy_deg: [0.0, 0.0, 14.23]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0024, 0.1814, 0.0]
  rpy_deg: [0.0, 0.0, 174.45]
  scale: 1.0
