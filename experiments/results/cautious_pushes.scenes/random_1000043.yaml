format: msdm-scene/1
name: random_1000043
objects:
- class: sugar_box
  xyz: [-0.1898, 0.1169, 0.0]
  rpy_deg: [0.0, 0.0, 14.48]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1408, 0.209, 0.0]
  rpy_deg: [0.0, 0.0, -88.61]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2076, 0.265, 0.0154]
  rpy_deg: [-112.97, 90.0, 34.99]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0068, 0.1155, 0.0]
  rpy_deg: [0.0, 0.0, 49.68]
  scale: 0.9
- class: master_chef_can
  xyz: [0.0158, 0.2698, 0.0]
  rpy_deg: [0.0, 0.0, 45.83]
  scale: 0.9
- class: mug
  xyz: [0.1084, 0.1339, 0.0]
  rpy_deg: [0.0, 0.0, -106.31]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3152, 0.0669, 0.0]
  rpy_deg: [0.0, 0.0, -8.82]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3257, 0.0592, 0.0]
  rpy_deg: [0.0, 0.0, 107.22]
  scale: 1.1
- class: windex_bottle
  xyz: [0.3131, 0.2965, 0.0]
  rpy_deg: [0.0, 0.0, -131.63]
  scale: 1.0
