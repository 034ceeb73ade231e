format: msdm-scene/1
name: random_1000077
objects:
- class: potted_meat_can
  xyz: [0.1661, 0.0826, 0.0]
  rpy_deg: [0.0, 0.0, 148.89]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1977, 0.1994, 0.0]
  rpy_deg: [0.0, 0.0, 34.45]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0374, 0.1126, 0.0]
  rpy_deg: [0.0, 0.0, 88.81]
  scale: 0.9
- class: sugar_box
  xyz: [0.332, 0.3358, 0.0]
  rpy_deg: [0.0, 0.0, -88.43]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2223, 0.1521, 0.0]
  rpy_deg: [0.0, 0.0, -120.69]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0725, 0.0729, 0.0]
  rpy_deg: [0.0, 0.0, -31.51]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1277, 0.1692, 0.0]
  rpy_deg: [0.0, 0.0, -7.99]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2531, 0.0679, 0.0]
  rpy_deg: [0.0, 0.01, -52.49]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2617, 0.2793, 0.0]
  rpy_deg: [0.0, 0.0, -23.75]
  scale: 1.0
