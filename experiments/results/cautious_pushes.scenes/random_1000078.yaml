format: msdm-scene/1
name: random_1000078
objects:
- class: tomato_soup_can
  xyz: [-0.0499, 0.1022, 0.0]
  rpy_deg: [0.0, 0.0, -31.28]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3418, 0.2129, 0.0]
  rpy_deg: [0.0, 0.0, 18.45]
  scale: 1.1
- class: chips_can
  xyz: [-0.1873, 0.2714, 0.0]
  rpy_deg: [0.0, 0.0, -11.69]
  scale: 1.1
- class: mug
  xyz: [0.2844, 0.1952, 0.0]
  rpy_deg: [0.0, 0.0, -58.15]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1978, 0.1254, 0.0]
  rpy_deg: [0.0, 0.0, -95.25]
  scale: 1.0
- class: cracker_box
  xyz: [0.2823, 0.2872, 0.0]
  rpy_deg: [0.0, 0.0, 68.14]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.088, 0.2696, 0.0]
  rpy_deg: [0.0, 0.0, -50.79]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0662, 0.0925, 0.0]
  rpy_deg: [0.0, 0.0, -170.03]
  scale: 1.1
- class: mug
  xyz: [-0.0025, 0.314, 0.0]
  rpy_deg: [0.0, 0.0, 179.38]
  scale: 1.1
- class: wood_block
  xyz: [0.2216, 0.0613, 0.0]
  rpy_deg: [0.0, 0.0, 106.13]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1642, 0.1848, 0.0]
  rpy_deg: [0.0, 0.0, -125.46]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0608, 0.2038, 0.0]
  rpy_deg: [0.0, 0.0, -3.99]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3166, 0.0798, 0.0]
  rpy_deg: [0.0, 0.0, -146.09]
  scale: 0.9
