format: msdm-scene/1
name: hard_7000030
objects:
- class: sugar_box
  xyz: [-0.3111, 0.1579, 0.0]
  rpy_deg: [0.0, 0.0, 105.46]
  scale: 1.0
- class: cracker_box
  xyz: [0.0277, 0.1292, 0.0]
  rpy_deg: [0.0, 0.0, 52.51]
  scale: 0.9
- class: mug
  xyz: [0.0174, 0.3216, 0.0]
  rpy_deg: [0.0, 0.0, -101.35]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.0785, 0.0842, 0.0]
  rpy_deg: [0.0, 0.0, 142.07]
  scale: 1.1
- class: pudding_box
  xyz: [0.0998, 0.2552, 0.0]
  rpy_deg: [0.0, -0.01, 113.01]
  scale: 1.1
- class: wood_block
  xyz: [-0.1924, 0.1243, 0.0]
  rpy_deg: [0.0, 0.0, 132.37]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1371, 0.1336, 0.0]
  rpy_deg: [0.0, 0.0, -144.32]
  scale: 1.1
- class: wood_block
  xyz: [-0.327, 0.064, 0.0]
  rpy_deg: [0.0, 0.0, 95.99]
  scale: 0.9
- class: chips_can
  xyz: [0.324, 0.1397, 0.0]
  rpy_deg: [0.0, 0.0, 39.12]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0805, 0.2868, 0.0]
  rpy_deg: [0.0, 0.0, -37.98]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1771, 0.2836, 0.0]
  rpy_deg: [0.0, 0.0, -144.14]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2914, 0.3466, 0.0]
  rpy_deg: [0.0, 0.01, -47.81]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2352, 0.1037, 0.0]
  rpy_deg: [0.0, 0.0, -11.93]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3304, 0.3441, 0.0]
  rpy_deg: [0.0, 0.0, -177.41]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1802, 0.3372, 0.0]
  rpy_deg: [0.0, 0.0, -23.06]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3101, 0.2598, 0.0]
  rpy_deg: [0.0, 0.0, -57.14]
  scale: 0.9
- class: chips_can
  xyz: [0.3356, 0.0485, 0.0]
  rpy_deg: [0.0, 0.0, 96.94]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3513, 0.3114, 0.0]
  rpy_deg: [0.0, 0.0, -71.21]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2478, 0.0508, 0.0]
  rpy_deg: [0.0, 0.0, 4.17]
  scale: 0.9
- class: sugar_box
  xyz: [0.0012, 0.0486, 0.0]
  rpy_deg: [0.0, 0.0, -118.04]
  scale: 1.0
- class: master_chef_can
  xyz: [0.284, 0.246, 0.0]
  rpy_deg: [0.0, 0.0, 130.48]
  scale: 0.9
- class: sugar_box
  xyz: [0.1263, 0.0331, 0.0]
  rpy_deg: [0.0, 0.0, 100.03]
  scale: 1.0
