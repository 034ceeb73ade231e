format: msdm-scene/1
name: hard_7000047
objects:
- class: mustard_bottle
  xyz: [-0.2183, 0.1384, 0.0]
  rpy_deg: [0.0, 0.0, 35.28]
  scale: 1.1
- class: chips_can
  xyz: [0.2272, 0.1126, 0.0]
  rpy_deg: [0.0, 0.0, -178.41]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0703, 0.116, 0.0]
  rpy_deg: [0.0, 0.0, -61.18]
  scale: 0.9
- class: cracker_box
  xyz: [0.0511, 0.0567, 0.0]
  rpy_deg: [0.0, 0.0, 81.46]
  scale: 1.0
- class: pudding_box
  xyz: [0.2573, 0.2795, 0.0]
  rpy_deg: [0.0, 0.0, -162.23]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.319, 0.1121, 0.0]
  rpy_deg: [0.0, 0.0, 23.65]
  scale: 0.9
- class: mug
  xyz: [0.0596, 0.3183, 0.0]
  rpy_deg: [0.0, 0.0, -110.44]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0938, 0.142, 0.0]
  rpy_deg: [0.0, 0.0, 78.98]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3321, 0.1411, 0.0]
  rpy_deg: [0.0, 0.0, -68.5]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2917, 0.2894, 0.0]
  rpy_deg: [0.0, 0.0, 53.22]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1257, 0.2677, 0.0]
  rpy_deg: [0.0, 0.0, -73.08]
  scale: 1.1
- class: master_chef_can
  xyz: [0.165, 0.265, 0.0]
  rpy_deg: [0.0, 0.0, 2.66]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0244, 0.2846, 0.0]
  rpy_deg: [0.0, 0.0, 149.92]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1475, 0.3577, 0.0]
  rpy_deg: [0.0, 0.0, 76.42]
  scale: 1.0
- class: chips_can
  xyz: [0.2798, 0.0476, 0.0]
  rpy_deg: [0.0, 0.0, -173.27]
  scale: 1.0
- class: sugar_box
  xyz: [0.3435, 0.0599, 0.0]
  rpy_deg: [0.0, -0.01, -149.88]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3217, 0.3441, 0.0]
  rpy_deg: [0.0, 0.0, -42.64]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2469, 0.3443, 0.0]
  rpy_deg: [0.0, 0.01, 39.9]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1434, 0.0448, 0.0]
  rpy_deg: [0.0, 0.0, -106.27]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3653, 0.2927, 0.0]
  rpy_deg: [0.0, 0.0, 5.56]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1275, 0.1535, 0.0]
  rpy_deg: [0.0, 0.0, 119.66]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0903, 0.341, 0.0]
  rpy_deg: [0.0, 0.0, -93.9]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1821, 0.3575, 0.0]
  rpy_deg: [0.0, 0.0, 62.01]
  scale: 1.1
