format: msdm-scene/1
name: dense_1000086
objects:
- class: master_chef_can
  xyz: [0.0557, 0.2881, 0.0]
  rpy_deg: [0.0, 0.0, -157.85]
  scale: 0.9
- class: mug
  xyz: [0.1603, 0.2626, 0.0]
  rpy_deg: [0.0, 0.0, -26.12]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2667, 0.0929, 0.0]
  rpy_deg: [0.0, 0.0, -18.84]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.178, 0.1094, 0.0]
  rpy_deg: [0.0, 0.0, 153.74]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2625, 0.313, 0.0]
  rpy_deg: [0.0, 0.0, 74.04]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1036, 0.2187, 0.0]
  rpy_deg: [0.0, 0.0, -32.68]
  scale: 0.9
- class: wood_block
  xyz: [0.3159, 0.2155, 0.0]
  rpy_deg: [0.0, 0.0, 68.49]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0563, 0.0996, 0.0]
  rpy_deg: [0.0, 0.0, 1.51]
  scale: 1.1
- class: mug
  xyz: [0.1658, 0.1281, 0.0]
  rpy_deg: [0.0, 0.0, 123.83]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2982, 0.1479, 0.0]
  rpy_deg: [0.0, 0.0, 115.95]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2027, 0.2766, 0.0]
  rpy_deg: [0.0, 0.0, -18.52]
  scale: 1.0
- class: chips_can
  xyz: [-0.338, 0.2674, 0.0]
  rpy_deg: [0.0, 0.0, -155.29]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2136, 0.1819, 0.0]
  rpy_deg: [0.0, 0.0, -135.54]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0331, 0.3317, 0.0]
  rpy_deg: [0.0, 0.0, -3.66]
  scale: 1.0
- class: chips_can
  xyz: [0.0764, 0.1179, 0.0]
  rpy_deg: [0.0, 0.0, -5.76]
  scale: 0.9
- class: pudding_box
  xyz: [0.3317, 0.3584, 0.0]
  rpy_deg: [0.0, 0.0, 70.25]
  scale: 1.0
- class: pudding_box
  xyz: [0.1388, 0.0389, 0.0]
  rpy_deg: [0.0, 0.0, -103.67]
  scale: 1.1
- class: mug
  xyz: [-0.1153, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, 113.16]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.007, 0.2194, 0.0]
  rpy_deg: [0.0, 0.0, -111.85]
  scale: 1.1
- class: chips_can
  xyz: [-0.295, 0.3448, 0.0]
  rpy_deg: [0.0, 0.0, -122.67]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0159, 0.0494, 0.0]
  rpy_deg: [0.0, 0.0, 1.48]
  scale: 0.9
- class: sugar_box
  xyz: [-0.363, 0.075, 0.0]
  rpy_deg: [0.0, 0.0, -167.96]
  scale: 1.0
