format: msdm-scene/1
name: dense_1000052
objects:
- class: mustard_bottle
  xyz: [0.1002, 0.1897, 0.0]
  rpy_deg: [0.0, 0.0, 0.42]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0123, 0.2001, 0.0]
  rpy_deg: [0.0, 0.0, 170.1]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1925, 0.066, 0.0]
  rpy_deg: [0.0, 0.0, 135.12]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2528, 0.1448, 0.0]
  rpy_deg: [0.0, 0.0, -167.72]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0523, 0.1035, 0.0]
  rpy_deg: [0.0, 0.0, 136.52]
  scale: 1.1
- class: pudding_box
  xyz: [0.3368, 0.2286, 0.0]
  rpy_deg: [0.0, 0.0, 163.14]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2223, 0.2612, 0.0]
  rpy_deg: [0.0, 0.0, 138.95]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1869, 0.227, 0.0]
  rpy_deg: [0.0, 0.0, -164.29]
  scale: 1.1
- class: pudding_box
  xyz: [0.2228, 0.3502, 0.0]
  rpy_deg: [0.0, 0.0, -70.52]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2962, 0.059, 0.0]
  rpy_deg: [0.0, 0.0, -96.92]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2816, 0.2813, 0.0]
  rpy_deg: [0.0, 0.0, 5.87]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0347, 0.2983, 0.0]
  rpy_deg: [0.0, 0.0, -82.26]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0856, 0.3031, 0.0]
  rpy_deg: [0.0, 0.0, -34.53]
  scale: 0.9
- class: chips_can
  xyz: [-0.3611, 0.2954, 0.0]
  rpy_deg: [0.0, 0.0, 122.44]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2127, 0.0343, 0.0]
  rpy_deg: [0.0, 0.0, 71.07]
  scale: 0.9
- class: wood_block
  xyz: [0.0449, 0.0739, 0.0]
  rpy_deg: [0.0, 0.0, -22.18]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2346, 0.1689, 0.0]
  rpy_deg: [0.0, 0.0, 76.32]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3347, 0.0994, 0.0]
  rpy_deg: [0.0, 0.0, -148.19]
  scale: 1.1
- class: mug
  xyz: [0.3496, 0.1094, 0.0]
  rpy_deg: [0.0, 0.0, -48.96]
  scale: 0.9
- class: sugar_box
  xyz: [0.3677, 0.3388, 0.0]
  rpy_deg: [0.0, 0.0, 172.61]
  scale: 1.0
