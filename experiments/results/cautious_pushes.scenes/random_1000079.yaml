format: msdm-scene/1
name: random_1000079
objects:
- class: windex_bottle
  xyz: [0.0822, 0.1632, 0.0]
  rpy_deg: [0.0, 0.0, -28.42]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.224, 0.2183, 0.0]
  rpy_deg: [0.0, 0.0, 131.06]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2654, 0.1399, 0.0]
  rpy_deg: [0.0, 0.0, 83.9]
  scale: 0.9
- class: cracker_box
  xyz: [-0.2214, 0.0781, 0.0]
  rpy_deg: [0.0, 0.0, -100.99]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2671, 0.2933, 0.0]
  rpy_deg: [-0.01, 0.01, 162.28]
  scale: 1.1
- class: sugar_box
  xyz: [0.1895, 0.1654, 0.0]
  rpy_deg: [0.0, 0.0, -38.87]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2049, 0.2701, 0.0]
  rpy_deg: [0.0, 0.0, -52.79]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.111, 0.1526, 0.0]
  rpy_deg: [0.0, 0.0, 30.34]
  scale: 1.0
- class: pudding_box
  xyz: [0.2654, 0.3236, 0.0]
  rpy_deg: [0.01, 0.0, 27.34]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0724, 0.0629, 0.0325]
  rpy_deg: [89.97, -4.0, -103.5]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0498, 0.3199, 0.0]
  rpy_deg: [0.0, 0.0, 128.89]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0169, 0.228, 0.0]
  rpy_deg: [0.0, 0.0, 79.72]
  scale: 0.9
