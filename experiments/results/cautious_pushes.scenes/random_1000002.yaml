format: msdm-scene/1
name: random_1000002
objects:
- class: mug
  xyz: [0.2468, 0.3331, 0.0]
  rpy_deg: [0.0, 0.0, -118.14]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2424, 0.1841, 0.0]
  rpy_deg: [0.0, 0.0, -16.74]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3171, 0.1083, 0.0]
  rpy_deg: [0.0, 0.0, 49.42]
  scale: 1.0
- class: chips_can
  xyz: [0.1819, 0.1077, 0.0]
  rpy_deg: [0.0, 0.0, 57.11]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1406, 0.0733, 0.0]
  rpy_deg: [0.0, 0.0, 142.95]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2957, 0.2455, 0.0]
  rpy_deg: [0.0, 0.0, 143.39]
  scale: 1.1
- class: chips_can
  xyz: [-0.065, 0.2314, 0.0]
  rpy_deg: [0.0, 0.0, -8.51]
  scale: 1.0
- class: cracker_box
  xyz: [0.0847, 0.2029, 0.0]
  rpy_deg: [0.0, 0.0, 41.25]
  scale: 0.9
- class: wood_block
  xyz: [-0.3452, 0.2739, 0.0]
  rpy_deg: [0.0, 0.0, -83.77]
  scale: 1.0
- class: pudding_box
  xyz: [0.0161, 0.1392, 0.0]
  rpy_deg: [0.0, 0.0, -37.59]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0395, 0.3285, 0.0]
  rpy_deg: [0.0, 0.0, -96.34]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2135, 0.3126, 0.0]
  rpy_deg: [0.0, 0.0, 102.95]
  scale: 1.1
