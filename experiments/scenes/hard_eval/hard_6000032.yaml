format: msdm-scene/1
name: hard_6000032
objects:
- class: potted_meat_can
  xyz: [0.1442, 0.253, 0.0]
  rpy_deg: [0.0, 0.0, -167.0]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0242, 0.0679, 0.0]
  rpy_deg: [0.0, 0.0, -50.85]
  scale: 1.0
- class: chips_can
  xyz: [-0.1291, 0.0765, 0.0]
  rpy_deg: [0.0, 0.0, -123.73]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0191, 0.2573, 0.0]
  rpy_deg: [0.0, 0.0, -91.28]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3142, 0.3342, 0.0]
  rpy_deg: [0.0, 0.0, 105.51]
  scale: 1.0
- class: chips_can
  xyz: [0.3239, 0.0465, 0.0]
  rpy_deg: [0.0, 0.0, -126.88]
  scale: 1.1
- class: chips_can
  xyz: [-0.2495, 0.1432, 0.0]
  rpy_deg: [0.0, 0.0, 107.3]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1713, 0.3506, 0.0]
  rpy_deg: [0.0, 0.0, -109.74]
  scale: 0.9
- class: cracker_box
  xyz: [0.1075, 0.1052, 0.0]
  rpy_deg: [0.0, 0.0, 69.01]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2536, 0.2621, 0.0]
  rpy_deg: [0.0, 0.0, -162.62]
  scale: 0.9
- class: mug
  xyz: [0.0377, 0.344, 0.0]
  rpy_deg: [0.0, 0.0, 170.26]
  scale: 0.9
- class: cracker_box
  xyz: [-0.3469, 0.1066, 0.0]
  rpy_deg: [0.0, 0.0, 3.1]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1509, 0.1645, 0.0]
  rpy_deg: [0.0, 0.0, -98.48]
  scale: 1.1
- class: sugar_box
  xyz: [0.249, 0.1111, 0.0]
  rpy_deg: [0.0, 0.01, 44.14]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2252, 0.055, 0.0]
  rpy_deg: [0.0, 0.0, 134.88]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3288, 0.3644, 0.0]
  rpy_deg: [0.0, 0.0, 66.05]
  scale: 0.9
- class: wood_block
  xyz: [-0.0391, 0.1515, 0.0]
  rpy_deg: [0.0, 0.0, 15.72]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2288, 0.3088, 0.0]
  rpy_deg: [0.0, 0.0, -61.48]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1528, 0.2627, 0.0]
  rpy_deg: [0.0, 0.0, -154.72]
  scale: 0.9
- class: sugar_box
  xyz: [0.3528, 0.1466, 0.0]
  rpy_deg: [0.0, 0.0, 86.04]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0841, 0.2599, 0.0]
  rpy_deg: [0.0, 0.0, 4.51]
  scale: 0.9
- class: mug
  xyz: [0.3471, 0.2796, 0.0]
  rpy_deg: [0.0, 0.0, -177.08]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0847, 0.3481, 0.0]
  rpy_deg: [0.0, 0.0, 78.82]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.3655, 0.2577, 0.0]
  rpy_deg: [0.0, 0.0, 170.48]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0664, 0.2608, 0.0]
  rpy_deg: [0.0, 0.0, 21.68]
  scale: 0.9
