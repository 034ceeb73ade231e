format: msdm-scene/1
name: random_1000016
objects:
- class: tuna_fish_can
  xyz: [-0.3415, 0.1399, 0.0]
  rpy_deg: [0.0, 0.0, -124.41]
  scale: 1.0
- class: mug
  xyz: [0.2107, 0.0958, 0.0]
  rpy_deg: [0.0, 0.0, -35.18]
  scale: 0.9
- class: chips_can
  xyz: [0.0933, 0.077, 0.0]
  rpy_deg: [0.0, 0.0, -65.13]
  scale: 1.0
- class: mug
  xyz: [0.2319, 0.228, 0.0]
  rpy_deg: [0.0, 0.0, -74.64]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2195, 0.2453, 0.0]
  rpy_deg: [0.0, 0.0, -31.28]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0266, 0.3087, 0.0]
  rpy_deg: [0.0, 0.0, 144.06]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2075, 0.0985, 0.0]
  rpy_deg: [0.0, 0.0, 9.92]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0257, 0.0822, 0.0]
  rpy_deg: [0.0, 0.0, -36.93]
  scale: 0.9
