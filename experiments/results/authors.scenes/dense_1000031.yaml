format: msdm-scene/1
name: dense_1000031
objects:
- class: cracker_box
  xyz: [-0.1733, 0.2918, 0.0]
  rpy_deg: [0.0, 0.0, 114.89]
  scale: 1.0
- class: chips_can
  xyz: [-0.1135, 0.12, 0.0]
  rpy_deg: [0.0, 0.0, -4.96]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.194, 0.1408, 0.0]
  rpy_deg: [0.0, 0.0, 3.5]
  scale: 1.1
- class: wood_block
  xyz: [0.3493, 0.2225, 0.0]
  rpy_deg: [0.0, 0.0, -176.97]
  scale: 0.9
- class: sugar_box
  xyz: [0.0911, 0.0832, 0.0]
  rpy_deg: [0.0, 0.0, 169.08]
  scale: 0.9
- class: chips_can
  xyz: [0.0229, 0.1521, 0.0]
  rpy_deg: [0.0, 0.0, -102.0]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1814, 0.2866, 0.0]
  rpy_deg: [0.0, 0.0, 67.87]
  scale: 1.0
- class: wood_block
  xyz: [0.3005, 0.3189, 0.0]
  rpy_deg: [0.0, 0.0, -89.22]
  scale: 1.0
- class: pudding_box
  xyz: [0.0375, 0.2774, 0.0]
  rpy_deg: [0.0, 0.0, -147.98]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.331, 0.0869, 0.0]
  rpy_deg: [0.0, 0.0, 174.8]
  scale: 1.0
- class: chips_can
  xyz: [-0.2119, 0.0766, 0.0]
  rpy_deg: [0.0, 0.0, -31.39]
  scale: 1.1
- class: pudding_box
  xyz: [0.2448, 0.0471, 0.0]
  rpy_deg: [0.0, 0.0, 109.22]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.3377, 0.312, 0.0]
  rpy_deg: [0.0, 0.0, -144.23]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2551, 0.192, 0.0]
  rpy_deg: [0.0, 0.0, -78.52]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.0658, 0.2302, 0.0]
  rpy_deg: [0.0, 0.0, 142.2]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2861, 0.1183, 0.0]
  rpy_deg: [0.0, 0.0, 95.04]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0184, 0.0791, 0.0]
  rpy_deg: [0.0, 0.0, 5.01]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0812, 0.3482, 0.0]
  rpy_deg: [0.0, 0.0, -122.65]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0759, 0.0471, 0.0]
  rpy_deg: [0.0, 0.0, -139.69]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0276, 0.1896, 0.0]
  rpy_deg: [0.0, 0.0, -39.4]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1112, 0.1907, 0.0]
  rpy_deg: [0.0, 0.0, 5.25]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0323, 0.3394, 0.0]
  rpy_deg: [0.0, 0.0, -64.25]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3518, 0.1565, 0.0]
  rpy_deg: [0.0, 0.0, 89.52]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3418, 0.0515, 0.0]
  rpy_deg: [0.0, 0.0, -138.15]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2678, 0.2218, 0.0]
  rpy_deg: [0.0, 0.0, 173.14]
  scale: 1.1
