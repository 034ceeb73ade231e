format: msdm-scene/1
name: random_1000042
objects:
- class: mustard_bottle
  xyz: [0.1709, 0.3088, 0.0]
  rpy_deg: [0.0, 0.0, -98.15]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1599, 0.2052, 0.0]
  rpy_deg: [0.0, 0.0, 160.77]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0546, 0.3196, 0.0]
  rpy_deg: [0.0, 0.0, 108.52]
  scale: 0.9
