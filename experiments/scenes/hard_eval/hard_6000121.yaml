format: msdm-scene/1
name: hard_6000121
objects:
- class: master_chef_can
  xyz: [-0.2875, 0.3408, 0.0]
  rpy_deg: [0.0, 0.0, 143.01]
  scale: 1.0
- class: mug
  xyz: [-0.13, 0.2549, 0.0]
  rpy_deg: [0.0, 0.0, -115.22]
  scale: 0.9
- class: wood_block
  xyz: [-0.0868, 0.139, 0.0]
  rpy_deg: [0.0, 0.0, -12.6]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2523, 0.3317, 0.0]
  rpy_deg: [0.0, 0.0, -28.42]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0681, 0.3125, 0.0]
  rpy_deg: [0.0, 0.0, -19.7]
  scale: 1.1
- class: sugar_box
  xyz: [0.0971, 0.1118, 0.0]
  rpy_deg: [0.0, 0.0, 165.01]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2102, 0.0821, 0.0]
  rpy_deg: [0.0, 0.0, 58.62]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2782, 0.1209, 0.0]
  rpy_deg: [0.0, 0.0, -71.17]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3092, 0.1192, 0.0]
  rpy_deg: [0.0, 0.0, 136.22]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.011, 0.1008, 0.0]
  rpy_deg: [0.0, 0.0, -111.02]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0339, 0.2949, 0.0]
  rpy_deg: [0.0, 0.0, 129.9]
  scale: 1.0
- class: pudding_box
  xyz: [0.148, 0.3417, 0.0]
  rpy_deg: [0.0, 0.0, 46.19]
  scale: 1.0
- class: sugar_box
  xyz: [0.1813, 0.112, 0.0]
  rpy_deg: [0.0, 0.0, 158.36]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3381, 0.2639, 0.0]
  rpy_deg: [0.0, 0.0, 12.87]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2065, 0.2544, 0.0]
  rpy_deg: [0.0, 0.0, 17.22]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2211, 0.2535, 0.0]
  rpy_deg: [0.0, 0.0, -48.43]
  scale: 0.9
- class: mug
  xyz: [-0.0928, 0.3311, 0.0]
  rpy_deg: [0.0, 0.0, -173.43]
  scale: 1.1
- class: mug
  xyz: [-0.3182, 0.2544, 0.0]
  rpy_deg: [0.0, 0.0, -150.87]
  scale: 0.9
- class: pudding_box
  xyz: [0.1023, 0.2587, 0.0]
  rpy_deg: [0.0, 0.0, 120.39]
  scale: 1.0
- class: chips_can
  xyz: [0.3286, 0.0431, 0.0]
  rpy_deg: [0.0, 0.0, -84.04]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0864, 0.0457, 0.0]
  rpy_deg: [0.0, 0.0, 97.55]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1862, 0.1547, 0.0]
  rpy_deg: [0.0, 0.0, -127.32]
  scale: 0.9
- class: sugar_box
  xyz: [0.3615, 0.1565, 0.0]
  rpy_deg: [0.0, 0.0, -177.96]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2053, 0.3611, 0.0]
  rpy_deg: [0.0, 0.0, 158.6]
  scale: 0.9
- class: sugar_box
  xyz: [0.1762, 0.0426, 0.0]
  rpy_deg: [0.0, 0.0, 89.57]
  scale: 1.1
