format: msdm-scene/1
name: hard_7000076
objects:
- class: potted_meat_can
  xyz: [0.3353, 0.3098, 0.0]
  rpy_deg: [0.0, 0.0, 27.61]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0153, 0.2361, 0.0]
  rpy_deg: [0.0, -0.01, -83.58]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1527, 0.1249, 0.0]
  rpy_deg: [0.0, 0.0, -6.07]
  scale: 1.1
- class: wood_block
  xyz: [0.27, 0.0949, 0.0]
  rpy_deg: [0.0, 0.0, 2.01]
  scale: 0.9
- class: wood_block
  xyz: [-0.0095, 0.0971, 0.0]
  rpy_deg: [0.0, 0.0, -137.77]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0064, 0.3267, 0.0]
  rpy_deg: [0.0, 0.0, 149.81]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1692, 0.3269, 0.0]
  rpy_deg: [0.0, 0.0, -170.32]
  scale: 1.1
- class: wood_block
  xyz: [-0.2524, 0.0801, 0.0]
  rpy_deg: [0.0, 0.0, 103.38]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1228, 0.2585, 0.0]
  rpy_deg: [0.0, 0.0, 28.21]
  scale: 0.9
- class: wood_block
  xyz: [-0.1506, 0.058, 0.0]
  rpy_deg: [0.0, 0.0, -6.61]
  scale: 1.0
- class: pudding_box
  xyz: [0.2186, 0.3096, 0.0]
  rpy_deg: [0.0, 0.0, 169.14]
  scale: 1.0
- class: chips_can
  xyz: [-0.3369, 0.0636, 0.0]
  rpy_deg: [0.0, 0.0, 107.32]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3397, 0.323, 0.0]
  rpy_deg: [0.0, 0.0, -169.0]
  scale: 0.9
- class: sugar_box
  xyz: [0.3585, 0.097, 0.0]
  rpy_deg: [0.0, 0.0, 152.23]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2606, 0.3181, 0.0]
  rpy_deg: [0.0, 0.0, -151.86]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3224, 0.1646, 0.0]
  rpy_deg: [0.0, 0.0, -81.62]
  scale: 0.9
- class: chips_can
  xyz: [-0.1529, 0.1472, 0.0]
  rpy_deg: [0.0, 0.0, 158.84]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2853, 0.2331, 0.0]
  rpy_deg: [0.0, 0.0, -106.75]
  scale: 1.0
- class: chips_can
  xyz: [-0.2316, 0.1647, 0.0]
  rpy_deg: [0.0, 0.0, -90.49]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1325, 0.2397, 0.0]
  rpy_deg: [0.0, 0.0, -68.07]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0866, 0.3537, 0.0]
  rpy_deg: [0.0, 0.0, -101.59]
  scale: 0.9
- class: pudding_box
  xyz: [0.2365, 0.2295, 0.0]
  rpy_deg: [0.0, 0.0, -84.59]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1627, 0.3316, 0.0]
  rpy_deg: [0.0, 0.0, 20.62]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0861, 0.3643, 0.0]
  rpy_deg: [0.0, 0.0, 165.76]
  scale: 0.9
