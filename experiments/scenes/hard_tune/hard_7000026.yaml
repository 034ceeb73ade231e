format: msdm-scene/1
name: hard_7000026
objects:
- class: tuna_fish_can
  xyz: [-0.1629, 0.3195, 0.0]
  rpy_deg: [0.0, 0.0, -142.33]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1102, 0.0682, 0.0]
  rpy_deg: [0.0, 0.0, 119.42]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2227, 0.2391, 0.0]
  rpy_deg: [0.0, 0.0, 139.31]
  scale: 0.9
- class: wood_block
  xyz: [0.2988, 0.109, 0.0]
  rpy_deg: [0.0, 0.0, -129.58]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0246, 0.261, 0.0]
  rpy_deg: [0.0, 0.0, 120.01]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3463, 0.2976, 0.0]
  rpy_deg: [0.0, 0.0, 9.01]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1217, 0.3342, 0.0]
  rpy_deg: [0.0, 0.0, -26.9]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2875, 0.0858, 0.0]
  rpy_deg: [0.0, 0.0, -149.36]
  scale: 1.1
- class: wood_block
  xyz: [0.087, 0.0925, 0.0]
  rpy_deg: [0.0, 0.0, 30.92]
  scale: 1.1
- class: chips_can
  xyz: [0.1819, 0.1405, 0.0]
  rpy_deg: [0.0, 0.0, -36.33]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1969, 0.3506, 0.0]
  rpy_deg: [-0.01, 0.0, 30.59]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2004, 0.1292, 0.0]
  rpy_deg: [0.0, 0.0, 60.45]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2883, 0.3089, 0.0]
  rpy_deg: [0.0, 0.0, -4.96]
  scale: 1.0
- class: sugar_box
  xyz: [0.2328, 0.0552, 0.0]
  rpy_deg: [0.0, 0.0, 68.66]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2333, 0.297, 0.0]
  rpy_deg: [0.0, 0.0, 11.91]
  scale: 1.0
- class: sugar_box
  xyz: [0.0376, 0.1718, 0.0]
  rpy_deg: [0.0, -0.01, 94.93]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0992, 0.2447, 0.0]
  rpy_deg: [0.0, 0.0, 19.37]
  scale: 0.9
- class: cracker_box
  xyz: [-0.02, 0.0938, 0.0]
  rpy_deg: [0.0, 0.0, -158.43]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0368, 0.3492, 0.0]
  rpy_deg: [0.0, 0.0, -89.46]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0721, 0.3397, 0.0]
  rpy_deg: [0.0, 0.0, 61.49]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2774, 0.2904, 0.0]
  rpy_deg: [0.0, 0.0, -169.78]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1545, 0.2432, 0.0]
  rpy_deg: [0.0, 0.0, -166.36]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3763, 0.2483, 0.0]
  rpy_deg: [0.0, 0.0, -2.47]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1546, 0.2593, 0.0]
  rpy_deg: [-0.01, -0.01, 159.53]
  scale: 0.9
- class: chips_can
  xyz: [0.3528, 0.0457, 0.0]
  rpy_deg: [0.0, 0.0, 92.19]
  scale: 0.9
