format: msdm-scene/1
name: random_1000033
objects:
- class: tomato_soup_can
  xyz: [-0.1747, 0.1825, 0.0]
  rpy_deg: [0.0, 0.0, 171.51]
  scale: 0.9
- class: cracker_box
  xyz: [0.2863, 0.298, 0.0]
  rpy_deg: [0.0, 0.0, 91.07]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0286, 0.1794, 0.0]
  rpy_deg: [0.0, 0.0, -28.04]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1561, 0.2955, 0.0]
  rpy_deg: [0.0, 0.0, 179.14]
  scale: 1.1
- class: wood_block
  xyz: [0.2148, 0.0956, 0.0]
  rpy_deg: [0.0, 0.0, -21.3]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2189, 0.0911, 0.0]
  rpy_deg: [0.0, 0.0, 121.25]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0281, 0.3608, 0.0]
  rpy_deg: [0.0, 0.0, -109.31]
  scale: 1.1
- class: chips_can
  xyz: [0.2985, 0.2183, 0.0]
  rpy_deg: [0.0, 0.0, 129.17]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0281, 0.0914, 0.0]
  rpy_deg: [0.0, 0.0, -106.28]
  scale: 0.9
