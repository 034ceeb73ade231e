format: msdm-scene/1
name: random_1000099
objects:
- class: master_chef_can
  xyz: [-0.321, 0.1231, 0.0]
  rpy_deg: [0.0, 0.0, -120.05]
  scale: 1.1
- class: pudding_box
  xyz: [0.3236, 0.3226, 0.0]
  rpy_deg: [0.0, 0.0, -121.14]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1508, 0.0701, 0.0]
  rpy_deg: [0.0, 0.0, -125.53]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1405, 0.2723, 0.0]
  rpy_deg: [0.0, 0.0, -123.15]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.088, 0.1835, 0.0]
  rpy_deg: [0.0, 0.0, -106.12]
  scale: 1.0
- class: cracker_box
  xyz: [0.1017, 0.117, 0.0]
  rpy_deg: [0.0, 0.0, -69.76]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2768, 0.0859, 0.0]
  rpy_deg: [0.0, 0.0, 76.43]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2152, 0.2445, 0.0]
  rpy_deg: [0.0, 0.0, -169.59]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0299, 0.3213, 0.0]
  rpy_deg: [0.0, 0.0, 13.17]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1015, 0.2906, 0.0]
  rpy_deg: [0.0, 0.0, 46.06]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.219, 0.2651, 0.0]
  rpy_deg: [0.0, 0.0, 21.54]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2142, 0.1506, 0.0]
  rpy_deg: [0.0, 0.0, -91.94]
  scale: 0.9
