format: msdm-scene/1
name: random_1000096
objects:
- class: bleach_cleanser
  xyz: [0.3183, 0.2249, 0.0]
  rpy_deg: [0.0, 0.0, -68.98]
  scale: 1.1
- class: sugar_box
  xyz: [0.1779, 0.0688, 0.0171]
  rpy_deg: [178.69, 90.0, -74.02]
  scale: 0.9
- class: wood_block
  xyz: [-0.0237, 0.3367, 0.0]
  rpy_deg: [0.0, 0.0, -90.43]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2988, 0.3377, 0.0]
  rpy_deg: [0.0, 0.0, 15.96]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1073, 0.1207, 0.0]
  rpy_deg: [0.0, 0.0, -128.06]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2543, 0.0915, 0.0]
  rpy_deg: [0.0, 0.0, 47.71]
  scale: 1.0
- class: pudding_box
  xyz: [0.0196, 0.1021, 0.0]
  rpy_deg: [0.0, 0.0, 8.15]
  scale: 1.0
- class: mug
  xyz: [-0.1425, 0.2743, 0.0]
  rpy_deg: [0.0, 0.0, -115.87]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1164, 0.2679, 0.0]
  rpy_deg: [0.0, 0.0, -58.02]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0225, 0.2254, 0.0]
  rpy_deg: [0.0, 0.0, -152.42]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3084, 0.3141, 0.0]
  rpy_deg: [0.0, 0.0, -104.62]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3036, 0.0879, 0.0]
  rpy_deg: [-0.01, 0.0, 6.92]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1777, 0.3576, 0.0]
  rpy_deg: [0.0, 0.0, -102.41]
  scale: 1.0
