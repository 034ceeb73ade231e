format: msdm-scene/1
name: random_1000097
objects:
- class: mustard_bottle
  xyz: [0.1205, 0.3117, 0.0]
  rpy_deg: [0.0, 0.0, 46.81]
  scale: 0.9
- class: wood_block
  xyz: [-0.0477, 0.1698, 0.0]
  rpy_deg: [0.0, 0.0, 37.01]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0031, 0.339, 0.0]
  rpy_deg: [0.0, 0.0, 63.52]
  scale: 1.1
- class: pudding_box
  xyz: [0.2231, 0.2302, 0.0]
  rpy_deg: [0.0, 0.0, -21.4]
  scale: 0.9
- class: cracker_box
  xyz: [-0.2098, 0.1072, 0.0]
  rpy_deg: [0.0, 0.0, -90.95]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0871, 0.0917, 0.0]
  rpy_deg: [0.0, 0.0, 11.98]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3432, 0.3107, 0.0]
  rpy_deg: [0.0, 0.0, 105.99]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.3154, 0.2907, 0.0]
  rpy_deg: [0.0, 0.0, 118.9]
  scale: 0.9
- class: sugar_box
  xyz: [-0.236, 0.2465, 0.0]
  rpy_deg: [0.0, 0.0, -20.15]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1448, 0.3053, 0.0]
  rpy_deg: [0.0, 0.0, 56.54]
  scale: 1.1
- class: chips_can
  xyz: [0.2073, 0.3226, 0.0]
  rpy_deg: [0.0, 0.0, 134.31]
  scale: 0.9
- class: pudding_box
  xyz: [0.3082, 0.1032, 0.0]
  rpy_deg: [0.0, 0.0, 146.79]
  scale: 1.0
