format: msdm-scene/1
name: random_1000046
objects:
- class: tuna_fish_can
  xyz: [0.0045, 0.0969, 0.0]
  rpy_deg: [0.0, 0.0, -153.21]
  scale: 1.1
- class: wood_block
  xyz: [0.0296, 0.3361, 0.0]
  rpy_deg: [0.0, 0.0, 172.88]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1646, 0.2969, 0.0]
  rpy_deg: [0.0, 0.0, 17.11]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.3074, 0.2003, 0.0]
  rpy_deg: [0.0, 0.0, -48.71]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0203, 0.2141, 0.0]
  rpy_deg: [0.0, 0.0, -36.54]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1835, 0.095, 0.0]
  rpy_deg: [0.0, 0.0, 19.6]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2576, 0.2698, 0.0]
  rpy_deg: [0.0, 0.0, 10.61]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2064, 0.1228, 0.0]
  rpy_deg: [0.0, 0.0, 164.06]
  scale: 1.1
