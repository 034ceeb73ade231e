format: msdm-scene/1
name: random_1000034
objects:
- class: potted_meat_can
  xyz: [0.0882, 0.2363, 0.0]
  rpy_deg: [0.0, -0.01, 126.9]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0462, 0.0717, 0.0]
  rpy_deg: [0.0, 0.0, -147.96]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0968, 0.2275, 0.0]
  rpy_deg: [0.0, 0.0, 17.59]
  scale: 1.1
- class: sugar_box
  xyz: [0.3232, 0.2443, 0.0]
  rpy_deg: [0.0, 0.0, 78.13]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.211, 0.0813, 0.0]
  rpy_deg: [0.0, 0.01, -27.96]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1409, 0.0703, 0.0]
  rpy_deg: [0.0, 0.0, 95.36]
  scale: 0.9
- class: wood_block
  xyz: [0.282, 0.0588, 0.0]
  rpy_deg: [0.0, 0.0, 119.97]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2315, 0.2269, 0.0]
  rpy_deg: [0.0, 0.0, -160.76]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3132, 0.2249, 0.0]
  rpy_deg: [0.0, 0.0, -93.91]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1706, 0.354, 0.0]
  rpy_deg: [0.0, 0.0, 78.29]
  scale: 0.9
- class: wood_block
  xyz: [0.159, 0.1632, 0.0]
  rpy_deg: [0.0, 0.0, -95.68]
  scale: 1.0
- class: mug
  xyz: [-0.0791, 0.1019, 0.0]
  rpy_deg: [0.0, 0.0, 9.83]
  scale: 1.1
- class: mug
  xyz: [-0.2377, 0.3057, 0.0]
  rpy_deg: [0.0, 0.0, -132.17]
  scale: 1.1
- class: sugar_box
  xyz: [0.3394, 0.1717, 0.0]
  rpy_deg: [0.0, 0.0, 49.45]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0983, 0.3331, 0.0]
  rpy_deg: [0.0, 0.0, -156.15]
  scale: 0.9
