format: msdm-scene/1
name: dense_1000010
objects:
- class: pudding_box
  xyz: [0.0042, 0.2501, 0.0]
  rpy_deg: [0.0, 0.0, -101.9]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.291, 0.2069, 0.0]
  rpy_deg: [0.0, 0.0, -61.11]
  scale: 0.9
- class: chips_can
  xyz: [-0.2451, 0.2909, 0.0]
  rpy_deg: [0.0, 0.0, -158.27]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0643, 0.0568, 0.0]
  rpy_deg: [0.0, 0.0, -84.93]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0888, 0.1046, 0.0]
  rpy_deg: [0.0, 0.0, 31.64]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0933, 0.2804, 0.0]
  rpy_deg: [0.0, 0.0, 156.59]
  scale: 1.0
- class: pudding_box
  xyz: [-0.219, 0.0543, 0.0]
  rpy_deg: [0.0, 0.0, 86.17]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0408, 0.1757, 0.0]
  rpy_deg: [0.0, 0.0, 20.54]
  scale: 0.9
- class: chips_can
  xyz: [-0.2685, 0.1911, 0.0]
  rpy_deg: [0.0, 0.0, -158.74]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1541, 0.3075, 0.0]
  rpy_deg: [0.0, 0.0, -43.19]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3178, 0.0827, 0.0]
  rpy_deg: [0.0, 0.0, -29.4]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3762, 0.2975, 0.0]
  rpy_deg: [0.0, 0.0, 177.36]
  scale: 0.9
- class: gelatin_box
  xyz: [0.344, 0.3501, 0.0]
  rpy_deg: [-0.01, -0.01, 160.42]
  scale: 1.0
- class: sugar_box
  xyz: [0.2275, 0.3287, 0.0]
  rpy_deg: [0.0, 0.01, 117.91]
  scale: 0.9
- class: mug
  xyz: [-0.3263, 0.2486, 0.0]
  rpy_deg: [0.0, 0.0, 110.84]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1659, 0.2406, 0.0]
  rpy_deg: [0.0, 0.0, -70.57]
  scale: 1.1
- class: mug
  xyz: [0.0953, 0.3116, 0.0]
  rpy_deg: [0.0, 0.0, -151.46]
  scale: 1.1
- class: mug
  xyz: [-0.3454, 0.1024, 0.0]
  rpy_deg: [0.0, 0.0, -43.84]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.21, 0.1072, 0.0]
  rpy_deg: [0.0, 0.0, 44.57]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3244, 0.3485, 0.0]
  rpy_deg: [0.0, 0.0, -79.46]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1802, 0.144, 0.0]
  rpy_deg: [0.0, -0.01, -60.97]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0018, 0.082, 0.0]
  rpy_deg: [0.0, 0.0, -16.83]
  scale: 0.9
- class: mug
  xyz: [0.0007, 0.3257, 0.0]
  rpy_deg: [0.0, 0.0, 128.44]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1221, 0.0783, 0.0]
  rpy_deg: [0.0, 0.0, -166.88]
  scale: 0.9
- class: chips_can
  xyz: [-0.0433, 0.1969, 0.0]
  rpy_deg: [0.0, 0.0, -135.71]
  scale: 0.9
