format: msdm-scene/1
name: hc_22_corner
objects:
- class: tuna_fish_can
  xyz: [-0.3535, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.347, 0.2745, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.245, 0.2745, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3198, 0.0933, 0.0]
  rpy_deg: [0.0, 0.0, 3.83]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1294, 0.0577, 0.0]
  rpy_deg: [0.0, 0.0, 339.97]
  scale: 1.0
