format: msdm-scene/1
name: dense_1000037
objects:
- class: wood_block
  xyz: [-0.0367, 0.0966, 0.0]
  rpy_deg: [0.0, 0.0, -51.8]
  scale: 0.9
- class: windex_bottle
  xyz: [0.3279, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, 15.95]
  scale: 0.9
- class: chips_can
  xyz: [-0.2775, 0.1928, 0.0]
  rpy_deg: [0.0, 0.0, -146.68]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0781, 0.274, 0.0]
  rpy_deg: [0.0, 0.0, -14.44]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1139, 0.1804, 0.0]
  rpy_deg: [-0.01, 0.0, 1.37]
  scale: 0.9
- class: cracker_box
  xyz: [0.2875, 0.2002, 0.0]
  rpy_deg: [0.0, 0.0, 78.43]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.152, 0.3273, 0.0]
  rpy_deg: [0.0, 0.0, -168.88]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0462, 0.2139, 0.0]
  rpy_deg: [0.0, 0.0, 163.82]
  scale: 1.0
- class: chips_can
  xyz: [-0.1897, 0.0549, 0.0]
  rpy_deg: [0.0, 0.0, -8.18]
  scale: 0.9
- class: windex_bottle
  xyz: [0.3104, 0.08, 0.0]
  rpy_deg: [0.0, 0.0, 8.6]
  scale: 1.1
- class: mug
  xyz: [-0.1572, 0.1973, 0.0]
  rpy_deg: [0.0, 0.0, -174.19]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1608, 0.1128, 0.0]
  rpy_deg: [0.0, 0.0, -114.55]
  scale: 1.1
- class: sugar_box
  xyz: [0.1549, 0.2749, 0.0]
  rpy_deg: [0.0, 0.01, -46.52]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.319, 0.3363, 0.0]
  rpy_deg: [0.0, 0.0, 125.2]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0646, 0.3185, 0.0]
  rpy_deg: [0.0, 0.0, 162.59]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0685, 0.0588, 0.0]
  rpy_deg: [0.0, 0.0, -130.72]
  scale: 1.0
- class: wood_block
  xyz: [-0.2943, 0.0708, 0.0]
  rpy_deg: [0.0, 0.0, -63.4]
  scale: 1.1
- class: cracker_box
  xyz: [0.183, 0.1026, 0.0]
  rpy_deg: [0.0, 0.0, 173.33]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0203, 0.3505, 0.0]
  rpy_deg: [0.0, 0.0, 105.74]
  scale: 1.0
- class: gelatin_box
  xyz: [0.256, 0.3191, 0.0]
  rpy_deg: [-0.01, 0.0, -174.11]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2092, 0.2529, 0.0]
  rpy_deg: [0.0, 0.0, 123.22]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0408, 0.1972, 0.0]
  rpy_deg: [0.0, 0.0, -26.22]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3222, 0.2492, 0.0]
  rpy_deg: [0.0, 0.0, -62.64]
  scale: 1.0
