format: msdm-scene/1
name: random_1000060
objects:
- class: pudding_box
  xyz: [-0.2993, 0.1461, 0.0]
  rpy_deg: [0.0, 0.0, -158.1]
  scale: 1.1
- class: cracker_box
  xyz: [0.1439, 0.1568, 0.0]
  rpy_deg: [0.0, 0.0, -104.17]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2656, 0.2918, 0.0]
  rpy_deg: [0.0, 0.0, 24.15]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1042, 0.2743, 0.0]
  rpy_deg: [0.0, 0.0, 172.77]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0251, 0.3319, 0.0]
  rpy_deg: [0.0, 0.0, 65.97]
  scale: 1.0
- class: wood_block
  xyz: [0.0718, 0.0758, 0.0424]
  rpy_deg: [-89.85, 90.0, 56.28]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3215, 0.281, 0.0]
  rpy_deg: [0.0, 0.0, -37.23]
  scale: 1.1
- class: mug
  xyz: [-0.3405, 0.0546, 0.0]
  rpy_deg: [0.0, 0.0, 2.47]
  scale: 0.9
- class: mug
  xyz: [-0.2054, 0.0595, 0.0]
  rpy_deg: [0.0, 0.0, 37.26]
  scale: 0.9
