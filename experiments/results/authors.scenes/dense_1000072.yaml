format: msdm-scene/1
name: dense_1000072
objects:
- class: mustard_bottle
  xyz: [0.1871, 0.3258, 0.0]
  rpy_deg: [0.0, 0.0, 151.75]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2582, 0.1764, 0.0]
  rpy_deg: [0.0, 0.0, 81.98]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3171, 0.3483, 0.0]
  rpy_deg: [0.0, 0.0, 137.38]
  scale: 0.9
- class: wood_block
  xyz: [0.0357, 0.3012, 0.0]
  rpy_deg: [0.0, 0.0, 139.52]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1615, 0.257, 0.0]
  rpy_deg: [0.0, 0.0, -86.48]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2949, 0.1442, 0.0]
  rpy_deg: [0.0, 0.0, -172.49]
  scale: 1.1
- class: cracker_box
  xyz: [-0.045, 0.0719, 0.0]
  rpy_deg: [0.0, 0.0, -79.95]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0174, 0.1859, 0.0]
  rpy_deg: [0.0, 0.0, 125.14]
  scale: 1.1
- class: chips_can
  xyz: [-0.2009, 0.0822, 0.0]
  rpy_deg: [0.0, 0.0, -85.33]
  scale: 1.0
- class: cracker_box
  xyz: [0.2677, 0.0929, 0.0]
  rpy_deg: [0.0, 0.0, -69.51]
  scale: 1.1
- class: chips_can
  xyz: [0.2862, 0.3219, 0.0]
  rpy_deg: [0.0, 0.0, 45.9]
  scale: 1.0
- class: chips_can
  xyz: [0.0968, 0.1552, 0.0]
  rpy_deg: [0.0, 0.0, -80.25]
  scale: 1.1
- class: mug
  xyz: [-0.1165, 0.3343, 0.0]
  rpy_deg: [0.0, 0.0, -170.17]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0985, 0.1616, 0.0]
  rpy_deg: [0.0, 0.0, 96.56]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1673, 0.2395, 0.0]
  rpy_deg: [0.0, 0.0, 72.25]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3401, 0.2595, 0.0]
  rpy_deg: [0.0, 0.0, 122.12]
  scale: 0.9
- class: chips_can
  xyz: [-0.2097, 0.346, 0.0]
  rpy_deg: [0.0, 0.0, 114.49]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2746, 0.25, 0.0]
  rpy_deg: [0.0, 0.0, 113.02]
  scale: 0.9
- class: chips_can
  xyz: [0.0874, 0.0636, 0.0]
  rpy_deg: [0.0, 0.0, -25.93]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3313, 0.0644, 0.0]
  rpy_deg: [0.0, 0.0, -167.12]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0538, 0.2331, 0.0]
  rpy_deg: [0.0, 0.0, 60.72]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3541, 0.2063, 0.0]
  rpy_deg: [0.0, 0.0, -174.3]
  scale: 0.9
