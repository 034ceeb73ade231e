format: msdm-scene/1
name: hard_6000009
objects:
- class: potted_meat_can
  xyz: [-0.1752, 0.2845, 0.0]
  rpy_deg: [0.0, 0.0, -173.59]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0356, 0.2948, 0.0]
  rpy_deg: [0.0, 0.0, 49.31]
  scale: 1.0
- class: sugar_box
  xyz: [-0.291, 0.0425, 0.0]
  rpy_deg: [0.0, -0.01, 95.64]
  scale: 1.1
- class: chips_can
  xyz: [0.1073, 0.1421, 0.0]
  rpy_deg: [0.0, 0.0, 145.19]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1767, 0.2814, 0.0]
  rpy_deg: [0.0, 0.0, 40.36]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3009, 0.1386, 0.0]
  rpy_deg: [0.0, 0.0, -11.64]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0239, 0.1066, 0.0]
  rpy_deg: [0.0, 0.0, -95.35]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.233, 0.1303, 0.0]
  rpy_deg: [0.0, 0.0, 81.4]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3443, 0.1366, 0.0]
  rpy_deg: [0.0, 0.0, -167.5]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2411, 0.0597, 0.0]
  rpy_deg: [0.0, -0.01, 69.15]
  scale: 1.1
- class: chips_can
  xyz: [-0.1396, 0.0916, 0.0]
  rpy_deg: [0.0, 0.0, -47.7]
  scale: 1.1
- class: chips_can
  xyz: [0.1274, 0.0552, 0.0]
  rpy_deg: [0.0, 0.0, -68.12]
  scale: 0.9
- class: sugar_box
  xyz: [0.2209, 0.1564, 0.0]
  rpy_deg: [0.0, 0.0, 52.66]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2702, 0.273, 0.0]
  rpy_deg: [0.0, 0.0, -131.22]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.349, 0.0662, 0.0]
  rpy_deg: [0.0, 0.0, -16.63]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0583, 0.3374, 0.0]
  rpy_deg: [0.0, 0.0, -94.76]
  scale: 0.9
- class: mug
  xyz: [0.287, 0.2545, 0.0]
  rpy_deg: [0.0, 0.0, 77.36]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.357, 0.3513, 0.0]
  rpy_deg: [0.0, 0.0, 20.26]
  scale: 1.1
- class: mug
  xyz: [-0.3401, 0.3413, 0.0]
  rpy_deg: [0.0, 0.0, 47.84]
  scale: 1.1
- class: mug
  xyz: [0.1095, 0.3548, 0.0]
  rpy_deg: [0.0, 0.0, -110.94]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2102, 0.3554, 0.0]
  rpy_deg: [0.0, 0.0, -49.36]
  scale: 0.9
- class: mug
  xyz: [-0.1063, 0.2607, 0.0]
  rpy_deg: [0.0, 0.0, -82.57]
  scale: 0.9
