format: msdm-scene/1
name: hc_20_alcove
objects:
- class: potted_meat_can
  xyz: [0.0328, 0.3622, 0.0]
  rpy_deg: [0.0, 0.0, 281.05]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1027, 0.2743, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0328, 0.2843, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.1683, 0.2743, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0726, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [0.1317, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2289, 0.0563, 0.0]
  rpy_deg: [0.0, 0.0, 77.48]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.267, 0.1818, 0.0]
  rpy_deg: [0.0, 0.0, 227.76]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2602, 0.32, 0.0]
  rpy_deg: [0.0, 0.0, 116.48]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0233, 0.1984, 0.0]
  rpy_deg: [0.0, 0.0, 293.6]
  scale: 1.0
