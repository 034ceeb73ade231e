format: msdm-scene/1
name: random_1000053
objects:
- class: cracker_box
  xyz: [0.2444, 0.1501, 0.0]
  rpy_deg: [0.0, 0.0, 176.65]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.173, 0.256, 0.0]
  rpy_deg: [0.0, 0.0, -77.51]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3073, 0.1433, 0.0]
  rpy_deg: [0.0, 0.0, 126.38]
  scale: 1.0
- class: pudding_box
  xyz: [0.1739, 0.0396, 0.0]
  rpy_deg: [0.0, 0.0, 101.85]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0786, 0.2834, 0.0]
  rpy_deg: [0.0, 0.0, 53.15]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0613, 0.1471, 0.0]
  rpy_deg: [0.0, 0.0, 26.46]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1767, 0.2189, 0.0]
  rpy_deg: [0.0, 0.0, 51.88]
  scale: 0.9
