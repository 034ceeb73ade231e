format: msdm-scene/1
name: random_1000063
objects:
- class: pudding_box
  xyz: [0.1028, 0.3297, 0.0]
  rpy_deg: [0.0, 0.0, 61.63]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0044, 0.2403, 0.0]
  rpy_deg: [0.0, 0.0, -142.53]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1704, 0.1837, 0.0]
  rpy_deg: [0.0, 0.0, -179.77]
  scale: 1.0
- class: wood_block
  xyz: [-0.2177, 0.1834, 0.0]
  rpy_deg: [0.0, 0.0, -126.42]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1293, 0.0602, 0.0]
  rpy_deg: [0.0, 0.0, 153.23]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3485, 0.1014, 0.0]
  rpy_deg: [0.0, 0.0, 8.42]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2088, 0.3493, 0.0]
  rpy_deg: [0.0, 0.0, -125.52]
  scale: 1.0
- class: chips_can
  xyz: [-0.0609, 0.1277, 0.0]
  rpy_deg: [0.0, 0.0, 22.14]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1635, 0.3251, 0.0]
  rpy_deg: [0.0, 0.0, -68.76]
  scale: 1.1
