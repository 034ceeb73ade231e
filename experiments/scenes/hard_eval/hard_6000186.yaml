format: msdm-scene/1
name: hard_6000186
objects:
- class: wood_block
  xyz: [0.2007, 0.1225, 0.0]
  rpy_deg: [0.0, 0.0, -52.93]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2365, 0.2695, 0.0]
  rpy_deg: [0.0, 0.0, -88.57]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1033, 0.0966, 0.0]
  rpy_deg: [0.0, 0.0, 19.89]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0287, 0.149, 0.0]
  rpy_deg: [0.0, 0.0, 142.65]
  scale: 1.0
- class: cracker_box
  xyz: [0.2969, 0.1024, 0.0]
  rpy_deg: [0.0, 0.0, 163.02]
  scale: 1.0
- class: mug
  xyz: [0.3308, 0.2567, 0.0]
  rpy_deg: [0.0, 0.0, 9.97]
  scale: 1.1
- class: mug
  xyz: [-0.0817, 0.2528, 0.0]
  rpy_deg: [0.0, 0.0, -13.44]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2581, 0.3438, 0.0]
  rpy_deg: [0.0, 0.0, 77.98]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0504, 0.268, 0.0]
  rpy_deg: [0.0, 0.0, -33.32]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2115, 0.0687, 0.0]
  rpy_deg: [0.0, 0.0, -15.5]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1129, 0.0945, 0.0]
  rpy_deg: [0.0, 0.0, -142.99]
  scale: 1.1
- class: chips_can
  xyz: [-0.3535, 0.157, 0.0]
  rpy_deg: [0.0, 0.0, 30.59]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1697, 0.3251, 0.0]
  rpy_deg: [-0.01, 0.0, -17.87]
  scale: 1.0
- class: pudding_box
  xyz: [0.113, 0.305, 0.0]
  rpy_deg: [0.0, 0.0, 21.14]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0181, 0.3423, 0.0]
  rpy_deg: [0.0, 0.0, 98.12]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3251, 0.2479, 0.0]
  rpy_deg: [0.0, 0.0, -63.49]
  scale: 1.0
- class: mug
  xyz: [-0.228, 0.2409, 0.0]
  rpy_deg: [0.0, 0.0, 100.57]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0021, 0.092, 0.0]
  rpy_deg: [0.0, 0.0, 144.54]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3207, 0.3407, 0.0]
  rpy_deg: [0.0, 0.0, 130.04]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1841, 0.3435, 0.0]
  rpy_deg: [0.0, 0.0, 178.46]
  scale: 1.1
- class: chips_can
  xyz: [-0.3083, 0.0718, 0.0]
  rpy_deg: [0.0, 0.0, -96.13]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1087, 0.3508, 0.0]
  rpy_deg: [0.0, 0.0, 41.8]
  scale: 0.9
