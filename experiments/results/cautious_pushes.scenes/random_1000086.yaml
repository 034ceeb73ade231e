format: msdm-scene/1
name: random_1000086
objects:
- class: master_chef_can
  xyz: [0.0541, 0.282, 0.0]
  rpy_deg: [0.0, 0.0, -157.85]
  scale: 1.1
- class: mug
  xyz: [0.2624, 0.1057, 0.0]
  rpy_deg: [0.0, 0.0, 74.63]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3394, 0.3194, 0.0]
  rpy_deg: [0.0, 0.0, -145.57]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1503, 0.321, 0.0]
  rpy_deg: [0.0, 0.0, -81.93]
  scale: 0.9
- class: mug
  xyz: [0.1367, 0.1792, 0.0]
  rpy_deg: [0.0, 0.0, 61.92]
  scale: 0.9
- class: mug
  xyz: [-0.0647, 0.0827, 0.0]
  rpy_deg: [0.0, 0.0, 1.51]
  scale: 0.9
- class: mug
  xyz: [0.2304, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, 140.7]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1817, 0.0708, 0.0]
  rpy_deg: [0.0, 0.0, 104.53]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2034, 0.2892, 0.0]
  rpy_deg: [0.0, 0.0, -74.52]
  scale: 1.0
- class: chips_can
  xyz: [0.1561, 0.0636, 0.0]
  rpy_deg: [0.0, 0.0, -42.3]
  scale: 1.1
