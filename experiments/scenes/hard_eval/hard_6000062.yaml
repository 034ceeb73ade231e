format: msdm-scene/1
name: hard_6000062
objects:
- class: sugar_box
  xyz: [-0.1827, 0.1056, 0.0]
  rpy_deg: [0.0, 0.0, 54.49]
  scale: 0.9
- class: chips_can
  xyz: [-0.3382, 0.0716, 0.0]
  rpy_deg: [0.0, 0.0, -98.6]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1422, 0.3103, 0.0]
  rpy_deg: [0.0, 0.0, 175.85]
  scale: 1.1
- class: chips_can
  xyz: [0.2112, 0.099, 0.0]
  rpy_deg: [0.0, 0.0, 141.56]
  scale: 0.9
- class: wood_block
  xyz: [0.0745, 0.1127, 0.0]
  rpy_deg: [0.0, 0.0, 24.55]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1751, 0.3145, 0.0]
  rpy_deg: [0.0, 0.0, -53.69]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3399, 0.1495, 0.0]
  rpy_deg: [0.0, 0.0, -88.45]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0751, 0.1253, 0.0]
  rpy_deg: [0.0, 0.0, 128.56]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2868, 0.3225, 0.0]
  rpy_deg: [0.0, 0.0, 80.26]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3013, 0.1026, 0.0]
  rpy_deg: [0.0, 0.0, 53.97]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3553, 0.2623, 0.0]
  rpy_deg: [0.0, 0.0, 69.45]
  scale: 0.9
- class: sugar_box
  xyz: [0.1248, 0.0545, 0.0]
  rpy_deg: [0.0, 0.0, -58.37]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2863, 0.2472, 0.0]
  rpy_deg: [0.0, 0.0, -14.45]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0131, 0.2553, 0.0]
  rpy_deg: [0.0, 0.0, 65.1]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2264, 0.0632, 0.0]
  rpy_deg: [0.0, 0.0, 53.87]
  scale: 1.0
- class: chips_can
  xyz: [0.3579, 0.1584, 0.0]
  rpy_deg: [0.0, 0.0, -35.95]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0267, 0.3422, 0.0]
  rpy_deg: [0.0, 0.0, -132.37]
  scale: 1.1
- class: chips_can
  xyz: [0.1488, 0.1549, 0.0]
  rpy_deg: [0.0, 0.0, -127.0]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1104, 0.2407, 0.0]
  rpy_deg: [-0.01, 0.0, 120.52]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2358, 0.347, 0.0]
  rpy_deg: [0.0, 0.0, -92.25]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0766, 0.3529, 0.0]
  rpy_deg: [0.0, 0.0, 159.29]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1001, 0.028, 0.0]
  rpy_deg: [0.0, 0.0, -88.49]
  scale: 1.1
- class: mug
  xyz: [0.3502, 0.3269, 0.0]
  rpy_deg: [0.0, 0.0, 53.8]
  scale: 1.0
- class: chips_can
  xyz: [0.0082, 0.0626, 0.0]
  rpy_deg: [0.0, 0.0, -159.55]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1693, 0.2526, 0.0]
  rpy_deg: [0.0, 0.0, -50.29]
  scale: 1.0
