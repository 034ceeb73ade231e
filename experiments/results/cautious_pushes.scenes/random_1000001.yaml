format: msdm-scene/1
name: random_1000001
objects:
- class: wood_block
  xyz: [0.1461, 0.2025, 0.0]
  rpy_deg: [0.0, 0.0, -100.37]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0433, 0.1379, 0.0]
  rpy_deg: [0.0, 0.0, -168.11]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2576, 0.2322, 0.0]
  rpy_deg: [0.0, 0.0, -18.08]
  scale: 1.0
- class: chips_can
  xyz: [-0.2984, 0.2932, 0.0]
  rpy_deg: [0.0, 0.0, -121.08]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0015, 0.0399, 0.0]
  rpy_deg: [0.0, 0.0, 80.15]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0553, 0.3278, 0.0]
  rpy_deg: [0.0, 0.0, 125.92]
  scale: 1.0
- class: mug
  xyz: [-0.1871, 0.1352, 0.0]
  rpy_deg: [0.0, 0.0, -75.95]
  scale: 1.1
