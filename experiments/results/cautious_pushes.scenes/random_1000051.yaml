format: msdm-scene/1
name: random_1000051
objects:
- class: mustard_bottle
  xyz: [-0.1756, 0.2837, 0.0]
  rpy_deg: [0.0, 0.0, -124.28]
  scale: 1.1
- class: mug
  xyz: [-0.0928, 0.1198, 0.0]
  rpy_deg: [0.0, 0.0, 89.89]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.313, 0.0747, 0.0]
  rpy_deg: [0.0, 0.0, 25.46]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2367, 0.1416, 0.0]
  rpy_deg: [0.0, 0.0, 0.87]
  scale: 1.1
- class: mug
  xyz: [0.1727, 0.3433, 0.0]
  rpy_deg: [0.0, 0.0, -176.35]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3358, 0.3164, 0.0]
  rpy_deg: [0.0, 0.0, 157.65]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.179, 0.2214, 0.0]
  rpy_deg: [0.0, 0.0, 95.57]
  scale: 1.0
