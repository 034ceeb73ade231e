format: msdm-scene/1
name: dense_1000020
objects:
- class: tuna_fish_can
  xyz: [-0.2225, 0.1776, 0.0]
  rpy_deg: [0.0, 0.0, -30.94]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0656, 0.1088, 0.0]
  rpy_deg: [0.0, 0.0, 175.29]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0517, 0.2853, 0.0]
  rpy_deg: [0.0, 0.0, -42.59]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2411, 0.049, 0.0]
  rpy_deg: [0.0, 0.0, -135.71]
  scale: 1.0
- class: cracker_box
  xyz: [0.2459, 0.1981, 0.0]
  rpy_deg: [0.0, 0.0, -92.12]
  scale: 0.9
- class: gelatin_box
  xyz: [0.344, 0.0556, 0.0]
  rpy_deg: [0.01, 0.01, 96.41]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0526, 0.1399, 0.0]
  rpy_deg: [0.0, 0.0, 20.64]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3122, 0.1199, 0.0]
  rpy_deg: [0.0, 0.0, -154.14]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2199, 0.3183, 0.0]
  rpy_deg: [0.0, 0.0, -132.32]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1716, 0.3396, 0.0]
  rpy_deg: [0.0, 0.0, 77.2]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1212, 0.2356, 0.0]
  rpy_deg: [0.0, 0.0, 18.69]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3502, 0.2583, 0.0]
  rpy_deg: [0.0, 0.0, -109.18]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0507, 0.3004, 0.0]
  rpy_deg: [0.0, 0.0, -3.89]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0829, 0.2166, 0.0]
  rpy_deg: [0.0, 0.0, -74.74]
  scale: 0.9
- class: wood_block
  xyz: [0.1548, 0.1292, 0.0]
  rpy_deg: [0.0, 0.0, -16.08]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1859, 0.0616, 0.0]
  rpy_deg: [0.0, 0.0, -125.06]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3084, 0.233, 0.0]
  rpy_deg: [0.0, 0.0, -121.3]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0722, 0.0647, 0.0]
  rpy_deg: [0.0, 0.0, -74.39]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2623, 0.1303, 0.0]
  rpy_deg: [0.0, 0.0, -65.57]
  scale: 1.0
- class: pudding_box
  xyz: [0.1298, 0.0452, 0.0]
  rpy_deg: [0.0, 0.0, 109.88]
  scale: 0.9
- class: chips_can
  xyz: [0.3527, 0.1292, 0.0]
  rpy_deg: [0.0, 0.0, -43.23]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.3333, 0.3407, 0.0]
  rpy_deg: [0.0, 0.0, 112.05]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3418, 0.352, 0.0]
  rpy_deg: [0.0, 0.0, -13.39]
  scale: 1.0
