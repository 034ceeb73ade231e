format: msdm-scene/1
name: random_1000036
objects:
- class: cracker_box
  xyz: [0.1714, 0.1145, 0.0]
  rpy_deg: [0.0, 0.0, -174.28]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1016, 0.2989, 0.0]
  rpy_deg: [0.0, 0.0, -80.38]
  scale: 0.9
