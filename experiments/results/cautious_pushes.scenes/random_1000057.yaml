format: msdm-scene/1
name: random_1000057
objects:
- class: windex_bottle
  xyz: [-0.3008, 0.0663, 0.0]
  rpy_deg: [0.0, 0.0, 61.63]
  scale: 1.0
- class: pudding_box
  xyz: [0.2364, 0.203, 0.0]
  rpy_deg: [0.0, 0.0, -74.39]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1661, 0.0423, 0.0]
  rpy_deg: [0.0, 0.0, -84.65]
  scale: 1.1
