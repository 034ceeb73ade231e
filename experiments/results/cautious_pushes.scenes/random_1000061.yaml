format: msdm-scene/1
name: random_1000061
objects:
- class: chips_can
  xyz: [0.3533, 0.3137, 0.0]
  rpy_deg: [0.0, 0.0, -128.39]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1863, 0.122, 0.0]
  rpy_deg: [0.0, 0.0, -31.22]
  scale: 1.0
- class: sugar_box
  xyz: [0.103, 0.2153, 0.0]
  rpy_deg: [0.0, 0.0, -136.47]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1047, 0.3094, 0.0]
  rpy_deg: [0.0, 0.0, -138.62]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3085, 0.1836, 0.0]
  rpy_deg: [0.0, 0.0, -78.66]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2347, 0.1896, 0.0]
  rpy_deg: [0.0, 0.0, -106.75]
  scale: 0.9
- class: wood_block
  xyz: [-0.1349, 0.2498, 0.0]
  rpy_deg: [0.0, 0.0, 157.44]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0143, 0.2987, 0.0]
  rpy_deg: [0.0, 0.0, -169.44]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0575, 0.1611, 0.0]
  rpy_deg: [0.0, 0.0, 68.56]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3099, 0.0625, 0.0]
  rpy_deg: [0.0, 0.0, 162.5]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1434, 0.0583, 0.0]
  rpy_deg: [0.0, 0.0, -42.58]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1072, 0.3511, 0.0]
  rpy_deg: [0.0, 0.0, 16.89]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.214, 0.0398, 0.0]
  rpy_deg: [0.0, 0.0, -95.55]
  scale: 1.0
