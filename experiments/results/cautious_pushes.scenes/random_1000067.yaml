format: msdm-scene/1
name: random_1000067
objects:
- class: bleach_cleanser
  xyz: [0.2842, 0.212, 0.0]
  rpy_deg: [0.0, 0.0, 40.91]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0705, 0.2047, 0.0]
  rpy_deg: [0.0, 0.0, -82.85]
  scale: 1.0
- class: cracker_box
  xyz: [0.0771, 0.2008, 0.0]
  rpy_deg: [0.0, 0.0, -179.18]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3182, 0.2957, 0.0]
  rpy_deg: [0.0, 0.0, -155.29]
  scale: 0.9
