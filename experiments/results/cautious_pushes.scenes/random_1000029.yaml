format: msdm-scene/1
name: random_1000029
objects:
- class: windex_bottle
  xyz: [-0.1888, 0.1079, 0.0]
  rpy_deg: [0.0, 0.0, 35.84]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0469, 0.2155, 0.0]
  rpy_deg: [0.0, 0.0, -47.1]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3143, 0.3359, 0.0]
  rpy_deg: [0.0, 0.0, 86.35]
  scale: 1.0
- class: mug
  xyz: [-0.3172, 0.1253, 0.0]
  rpy_deg: [0.0, 0.0, 21.76]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0653, 0.1888, 0.0]
  rpy_deg: [0.0, 0.0, 116.75]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2214, 0.3505, 0.025]
  rpy_deg: [-174.37, 89.99, 114.34]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0225, 0.3115, 0.0]
  rpy_deg: [0.0, 0.0, 6.39]
  scale: 0.9
- class: mug
  xyz: [0.3177, 0.2133, 0.0]
  rpy_deg: [0.0, 0.0, -103.2]
  scale: 1.0
- class: chips_can
  xyz: [-0.1937, 0.3376, 0.0]
  rpy_deg: [0.0, 0.0, -59.57]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1842, 0.0783, 0.0]
  rpy_deg: [0.0, 0.0, 7.93]
  scale: 1.0
