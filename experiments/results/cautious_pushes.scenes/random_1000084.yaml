format: msdm-scene/1
name: random_1000084
objects:
- class: gelatin_box
  xyz: [-0.2023, 0.2184, 0.0]
  rpy_deg: [0.0, 0.0, -172.75]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.308, 0.2477, 0.0]
  rpy_deg: [0.0, 0.0, 123.1]
  scale: 1.1
- class: pudding_box
  xyz: [-0.106, 0.3066, 0.0]
  rpy_deg: [0.0, 0.0, -37.12]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2628, 0.1192, 0.0]
  rpy_deg: [0.0, 0.0, 73.91]
  scale: 1.1
- class: wood_block
  xyz: [-0.0629, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, -13.55]
  scale: 1.1
- class: mug
  xyz: [-0.3102, 0.3155, 0.0]
  rpy_deg: [0.0, 0.0, -41.72]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.007, 0.2992, 0.0]
  rpy_deg: [0.0, 0.0, 24.53]
  scale: 1.0
