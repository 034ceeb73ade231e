format: msdm-scene/1
name: random_1000038
objects:
- class: tuna_fish_can
  xyz: [0.2024, 0.0628, 0.0]
  rpy_deg: [0.0, 0.0, -71.28]
  scale: 1.0
- class: cracker_box
  xyz: [-0.3044, 0.3188, 0.0]
  rpy_deg: [0.0, 0.0, -100.97]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1004, 0.2444, 0.0]
  rpy_deg: [0.0, 0.0, -112.27]
  scale: 1.1
- class: master_chef_can
  xyz: [0.071, 0.2254, 0.0]
  rpy_deg: [0.0, 0.0, 47.43]
  scale: 1.1
- class: sugar_box
  xyz: [0.1777, 0.3017, 0.0]
  rpy_deg: [0.0, 0.0, 14.81]
  scale: 0.9
