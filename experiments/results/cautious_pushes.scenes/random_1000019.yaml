format: msdm-scene/1
name: random_1000019
objects:
- class: tomato_soup_can
  xyz: [-0.3379, 0.0352, 0.0]
  rpy_deg: [0.0, 0.0, -67.3]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2056, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, 96.48]
  scale: 1.1
- class: wood_block
  xyz: [0.1253, 0.244, 0.0]
  rpy_deg: [0.0, 0.0, 16.69]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2721, 0.0998, 0.0]
  rpy_deg: [0.0, 0.0, 61.81]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2782, 0.0696, 0.0]
  rpy_deg: [0.0, 0.0, 123.34]
  scale: 0.9
- class: mug
  xyz: [0.3355, 0.2537, 0.0]
  rpy_deg: [0.0, 0.0, -67.62]
  scale: 1.1
- class: mug
  xyz: [0.0013, 0.205, 0.0]
  rpy_deg: [0.0, 0.0, 19.75]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1212, 0.1655, 0.0]
  rpy_deg: [0.0, 0.0, -107.33]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0696, 0.3508, 0.0]
  rpy_deg: [0.0, 0.0, -75.04]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0374, 0.3601, 0.0]
  rpy_deg: [0.0, 0.0, 12.34]
  scale: 1.0
- class: sugar_box
  xyz: [0.3667, 0.0929, 0.0]
  rpy_deg: [0.0, 0.0, -2.94]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3453, 0.2523, 0.0]
  rpy_deg: [0.0, 0.0, -36.29]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1453, 0.079, 0.0]
  rpy_deg: [0.0, 0.0, -165.98]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0822, 0.2949, 0.0]
  rpy_deg: [0.0, 0.0, -118.33]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2082, 0.1541, 0.0]
  rpy_deg: [0.0, 0.0, 6.41]
  scale: 1.1
