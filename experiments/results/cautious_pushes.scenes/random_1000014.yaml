format: msdm-scene/1
name: random_1000014
objects:
- class: mug
  xyz: [0.3018, 0.0513, 0.0]
  rpy_deg: [0.0, 0.0, -1.23]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3196, 0.3592, 0.0]
  rpy_deg: [0.0, 0.01, -107.91]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3061, 0.3138, 0.0]
  rpy_deg: [0.0, 0.0, -54.91]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0187, 0.2278, 0.0]
  rpy_deg: [0.0, 0.0, -37.67]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0338, 0.0742, 0.0]
  rpy_deg: [0.0, 0.0, -150.75]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2668, 0.1419, 0.0]
  rpy_deg: [0.0, 0.0, 5.22]
  scale: 1.0
- class: mug
  xyz: [0.2308, 0.1995, 0.0]
  rpy_deg: [0.0, 0.0, 104.72]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1246, 0.1417, 0.0]
  rpy_deg: [0.0, 0.0, -23.39]
  scale: 1.0
