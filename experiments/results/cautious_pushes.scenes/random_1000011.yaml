format: msdm-scene/1
name: random_1000011
objects:
- class: bleach_cleanser
  xyz: [-0.062, 0.0931, 0.0]
  rpy_deg: [0.0, 0.0, 173.35]
  scale: 0.9
- class: cracker_box
  xyz: [0.1441, 0.1859, 0.0]
  rpy_deg: [0.0, 0.0, 0.36]
  scale: 0.9
- class: pudding_box
  xyz: [0.3324, 0.1231, 0.0]
  rpy_deg: [0.0, 0.0, -112.37]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0022, 0.332, 0.0]
  rpy_deg: [0.0, 0.0, -53.97]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2541, 0.2735, 0.0]
  rpy_deg: [0.0, 0.0, 16.31]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2637, 0.2951, 0.0]
  rpy_deg: [0.0, 0.0, -125.4]
  scale: 0.9
- class: mug
  xyz: [-0.1116, 0.2004, 0.0]
  rpy_deg: [0.0, 0.0, -126.98]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2064, 0.0717, 0.0]
  rpy_deg: [0.0, 0.0, -33.57]
  scale: 0.9
