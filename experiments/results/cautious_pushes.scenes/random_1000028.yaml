format: msdm-scene/1
name: random_1000028
objects:
- class: tomato_soup_can
  xyz: [0.1935, 0.1303, 0.0]
  rpy_deg: [0.0, 0.0, -76.15]
  scale: 1.0
