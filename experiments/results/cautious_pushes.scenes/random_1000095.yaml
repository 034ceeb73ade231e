format: msdm-scene/1
name: random_1000095
objects:
- class: mustard_bottle
  xyz: [-0.2762, 0.3189, 0.0]
  rpy_deg: [0.0, 0.0, -68.87]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.003, 0.2715, 0.0]
  rpy_deg: [0.0, 0.0, 147.99]
  scale: 1.1
- class: wood_block
  xyz: [0.1615, 0.1286, 0.0]
  rpy_deg: [0.0, 0.0, -155.86]
  scale: 1.1
- class: chips_can
  xyz: [-0.1239, 0.1155, 0.0]
  rpy_deg: [0.0, 0.0, -132.16]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2548, 0.0782, 0.0]
  rpy_deg: [0.0, 0.0, 7.21]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0259, 0.1517, 0.0]
  rpy_deg: [0.0, 0.0, -156.79]
  scale: 1.0
- class: wood_block
  xyz: [0.2238, 0.2436, 0.0]
  rpy_deg: [0.0, 0.0, 110.36]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1013, 0.3002, 0.0]
  rpy_deg: [0.0, 0.0, 179.38]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2623, 0.1803, 0.025]
  rpy_deg: [174.74, 89.99, -108.89]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3548, 0.2043, 0.0]
  rpy_deg: [0.0, 0.0, -178.06]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1809, 0.0672, 0.0]
  rpy_deg: [0.0, 0.0, 76.42]
  scale: 0.9
- class: cracker_box
  xyz: [0.3398, 0.1515, 0.0]
  rpy_deg: [0.0, 0.0, 166.92]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0183, 0.0671, 0.0]
  rpy_deg: [0.0, 0.0, 143.48]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1192, 0.3197, 0.0]
  rpy_deg: [0.0, 0.0, 134.79]
  scale: 1.0
