format: msdm-scene/1
name: random_1000044
objects:
- class: tuna_fish_can
  xyz: [-0.2921, 0.0597, 0.0]
  rpy_deg: [0.0, 0.0, -79.6]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2094, 0.2428, 0.0]
  rpy_deg: [0.0, 0.0, 152.47]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2549, 0.2932, 0.0]
  rpy_deg: [0.0, 0.0, 38.75]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1649, 0.2136, 0.0]
  rpy_deg: [0.0, 0.0, -36.0]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3181, 0.2276, 0.0]
  rpy_deg: [0.0, 0.0, -95.07]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0045, 0.3199, 0.0]
  rpy_deg: [0.0, 0.0, -1.66]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0501, 0.2546, 0.0]
  rpy_deg: [0.0, 0.0, 0.29]
  scale: 1.1
- class: pudding_box
  xyz: [0.2119, 0.1173, 0.0]
  rpy_deg: [0.0, 0.0, 10.87]
  scale: 1.1
- class: chips_can
  xyz: [-0.3531, 0.2679, 0.0]
  rpy_deg: [0.0, 0.0, 90.97]
  scale: 0.9
- class: sugar_box
  xyz: [0.1073, 0.3335, 0.0]
  rpy_deg: [0.0, 0.0, 113.09]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0335, 0.1717, 0.0]
  rpy_deg: [0.0, 0.0, 124.98]
  scale: 1.0
- class: chips_can
  xyz: [0.2964, 0.148, 0.0]
  rpy_deg: [0.0, 0.0, -10.79]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1637, 0.1297, 0.0]
  rpy_deg: [0.0, 0.0, -44.0]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1408, 0.3424, 0.0]
  rpy_deg: [0.0, 0.0, -118.89]
  scale: 0.9
