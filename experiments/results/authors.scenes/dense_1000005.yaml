format: msdm-scene/1
name: dense_1000005
objects:
- class: tuna_fish_can
  xyz: [-0.284, 0.3345, 0.0]
  rpy_deg: [0.0, 0.0, -167.34]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.3329, 0.2515, 0.0]
  rpy_deg: [0.0, 0.0, -36.36]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3508, 0.1003, 0.0]
  rpy_deg: [0.0, 0.0, -169.83]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0907, 0.3063, 0.0]
  rpy_deg: [0.0, 0.0, 29.25]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1904, 0.2218, 0.0]
  rpy_deg: [0.0, 0.0, -108.58]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3343, 0.1451, 0.0]
  rpy_deg: [0.0, 0.0, 57.25]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1639, 0.0877, 0.0]
  rpy_deg: [0.0, 0.0, -128.58]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0881, 0.2353, 0.0]
  rpy_deg: [0.0, 0.0, -151.25]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0564, 0.0973, 0.0]
  rpy_deg: [0.0, 0.0, -36.32]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0369, 0.3127, 0.0]
  rpy_deg: [0.0, 0.0, -17.98]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1718, 0.1931, 0.0]
  rpy_deg: [0.0, 0.0, 86.55]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2634, 0.0759, 0.0]
  rpy_deg: [0.0, 0.0, 44.2]
  scale: 0.9
- class: sugar_box
  xyz: [0.2192, 0.3397, 0.0]
  rpy_deg: [0.0, 0.0, -104.79]
  scale: 1.0
- class: cracker_box
  xyz: [0.0125, 0.1286, 0.0]
  rpy_deg: [0.0, 0.0, 132.81]
  scale: 0.9
- class: master_chef_can
  xyz: [0.123, 0.0618, 0.0]
  rpy_deg: [0.0, 0.0, 69.47]
  scale: 1.0
- class: wood_block
  xyz: [-0.0867, 0.1679, 0.0]
  rpy_deg: [0.0, 0.0, -111.16]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2296, 0.059, 0.0]
  rpy_deg: [0.0, 0.0, -171.68]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2804, 0.1228, 0.0]
  rpy_deg: [0.0, 0.0, 13.27]
  scale: 1.0
- class: wood_block
  xyz: [-0.2892, 0.2407, 0.0]
  rpy_deg: [0.0, 0.0, -73.68]
  scale: 0.9
- class: master_chef_can
  xyz: [0.0686, 0.3354, 0.0]
  rpy_deg: [0.0, 0.0, 44.09]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.145, 0.2908, 0.0]
  rpy_deg: [0.0, 0.0, 166.83]
  scale: 1.0
- class: mug
  xyz: [0.0015, 0.2112, 0.0]
  rpy_deg: [0.0, 0.0, 91.64]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3435, 0.0572, 0.0]
  rpy_deg: [0.0, 0.0, 54.17]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1365, 0.1531, 0.0]
  rpy_deg: [0.0, -0.01, -95.94]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3568, 0.3352, 0.0]
  rpy_deg: [0.0, 0.0, -152.6]
  scale: 1.1
