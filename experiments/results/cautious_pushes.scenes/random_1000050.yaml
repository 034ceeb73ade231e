format: msdm-scene/1
name: random_1000050
objects:
- class: tomato_soup_can
  xyz: [0.1733, 0.1237, 0.0]
  rpy_deg: [0.0, 0.0, 97.25]
  scale: 0.9
