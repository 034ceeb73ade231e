format: msdm-scene/1
name: dense_1000053
objects:
- class: cracker_box
  xyz: [0.2397, 0.1566, 0.0]
  rpy_deg: [0.0, 0.0, 176.65]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1756, 0.2581, 0.0]
  rpy_deg: [0.0, 0.0, -28.03]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0588, 0.0871, 0.0]
  rpy_deg: [0.0, 0.0, -112.44]
  scale: 0.9
- class: chips_can
  xyz: [-0.3541, 0.1244, 0.0]
  rpy_deg: [0.0, 0.0, 94.35]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1767, 0.0885, 0.0]
  rpy_deg: [0.0, 0.0, 39.07]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0275, 0.2224, 0.0]
  rpy_deg: [0.0, 0.0, 128.55]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2861, 0.244, 0.0]
  rpy_deg: [0.0, 0.0, -31.25]
  scale: 1.0
- class: chips_can
  xyz: [-0.0244, 0.3031, 0.0]
  rpy_deg: [0.0, 0.0, 21.67]
  scale: 1.0
- class: wood_block
  xyz: [0.0823, 0.1694, 0.0]
  rpy_deg: [0.0, 0.0, -44.19]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2269, 0.3377, 0.0]
  rpy_deg: [0.0, 0.0, -8.83]
  scale: 0.9
- class: mug
  xyz: [-0.2829, 0.049, 0.0]
  rpy_deg: [0.0, 0.0, -151.83]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.107, 0.1505, 0.0]
  rpy_deg: [0.0, 0.0, -28.36]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0599, 0.0472, 0.0]
  rpy_deg: [0.0, 0.0, 101.89]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1252, 0.3454, 0.0]
  rpy_deg: [0.0, 0.0, 51.36]
  scale: 0.9
- class: chips_can
  xyz: [0.323, 0.2786, 0.0]
  rpy_deg: [0.0, 0.0, 164.93]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2311, 0.3232, 0.0]
  rpy_deg: [0.0, 0.0, 71.24]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1114, 0.2432, 0.0]
  rpy_deg: [0.0, 0.0, 26.82]
  scale: 1.0
- class: mug
  xyz: [0.3172, 0.0705, 0.0]
  rpy_deg: [0.0, 0.0, -129.17]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2654, 0.1483, 0.0]
  rpy_deg: [0.0, 0.0, -143.3]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0655, 0.3529, 0.0]
  rpy_deg: [0.0, 0.0, 100.06]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3441, 0.3324, 0.0]
  rpy_deg: [0.0, 0.0, 170.07]
  scale: 1.0
- class: chips_can
  xyz: [0.3172, 0.1961, 0.0]
  rpy_deg: [0.0, 0.0, 27.89]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1372, 0.2025, 0.0]
  rpy_deg: [0.0, 0.0, -51.84]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1627, 0.0646, 0.0]
  rpy_deg: [0.0, 0.0, 32.44]
  scale: 1.0
