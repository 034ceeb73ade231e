format: msdm-scene/1
name: random_1000094
objects:
- class: windex_bottle
  xyz: [-0.2188, 0.32, 0.0]
  rpy_deg: [0.0, 0.0, 65.71]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2186, 0.2833, 0.0]
  rpy_deg: [0.0, 0.0, 152.26]
  scale: 1.0
