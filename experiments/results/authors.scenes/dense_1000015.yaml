format: msdm-scene/1
name: dense_1000015
objects:
- class: pudding_box
  xyz: [0.0565, 0.2764, 0.0]
  rpy_deg: [0.0, 0.0, 19.79]
  scale: 1.0
- class: cracker_box
  xyz: [0.1459, 0.298, 0.0]
  rpy_deg: [0.0, 0.0, 171.19]
  scale: 1.1
- class: wood_block
  xyz: [-0.2529, 0.3302, 0.0]
  rpy_deg: [0.0, 0.0, -78.01]
  scale: 0.9
- class: mug
  xyz: [0.325, 0.1602, 0.0]
  rpy_deg: [0.0, 0.0, -125.34]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0387, 0.3329, 0.0]
  rpy_deg: [0.0, 0.0, 76.98]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2323, 0.0753, 0.0]
  rpy_deg: [0.0, 0.0, 97.33]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2072, 0.1043, 0.0]
  rpy_deg: [0.0, 0.0, 76.19]
  scale: 1.1
- class: chips_can
  xyz: [-0.0455, 0.2547, 0.0]
  rpy_deg: [0.0, 0.0, 106.88]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1333, 0.1448, 0.0]
  rpy_deg: [0.0, 0.0, -130.09]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.3469, 0.0568, 0.0]
  rpy_deg: [0.0, 0.0, -7.99]
  scale: 0.9
- class: wood_block
  xyz: [-0.2486, 0.2119, 0.0]
  rpy_deg: [0.0, 0.0, -45.59]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2935, 0.3053, 0.0]
  rpy_deg: [0.0, 0.0, 116.39]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1475, 0.3162, 0.0]
  rpy_deg: [0.0, 0.0, 150.68]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3317, 0.1892, 0.0]
  rpy_deg: [0.0, 0.0, 46.93]
  scale: 1.0
- class: wood_block
  xyz: [0.052, 0.0616, 0.0]
  rpy_deg: [0.0, 0.0, 53.61]
  scale: 0.9
- class: chips_can
  xyz: [-0.3309, 0.2824, 0.0]
  rpy_deg: [0.0, 0.0, -2.36]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0842, 0.1581, 0.0]
  rpy_deg: [0.0, 0.0, 23.52]
  scale: 1.1
- class: mug
  xyz: [-0.0203, 0.1479, 0.0]
  rpy_deg: [0.0, 0.0, 130.4]
  scale: 1.0
- class: wood_block
  xyz: [0.2367, 0.2056, 0.0]
  rpy_deg: [0.0, 0.0, 76.08]
  scale: 1.1
