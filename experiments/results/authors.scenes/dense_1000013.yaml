format: msdm-scene/1
name: dense_1000013
objects:
- class: mustard_bottle
  xyz: [0.2221, 0.11, 0.0]
  rpy_deg: [0.0, 0.0, 39.89]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3403, 0.2607, 0.0]
  rpy_deg: [0.0, 0.0, 85.82]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1964, 0.2702, 0.0]
  rpy_deg: [0.0, 0.0, -62.23]
  scale: 0.9
- class: cracker_box
  xyz: [0.1544, 0.2894, 0.0]
  rpy_deg: [0.0, 0.0, 90.68]
  scale: 0.9
- class: wood_block
  xyz: [0.0022, 0.2283, 0.0]
  rpy_deg: [0.0, 0.0, -36.22]
  scale: 0.9
- class: wood_block
  xyz: [-0.1955, 0.0978, 0.0]
  rpy_deg: [0.0, 0.0, -146.92]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0803, 0.3306, 0.0]
  rpy_deg: [0.0, 0.0, -39.36]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1075, 0.1702, 0.0]
  rpy_deg: [0.0, 0.0, -133.13]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3057, 0.072, 0.0]
  rpy_deg: [0.0, 0.0, 147.33]
  scale: 0.9
- class: chips_can
  xyz: [0.2748, 0.3257, 0.0]
  rpy_deg: [0.0, 0.0, 7.35]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3215, 0.1157, 0.0]
  rpy_deg: [0.0, 0.0, 37.91]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0065, 0.1101, 0.0]
  rpy_deg: [0.0, 0.0, 164.29]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0012, 0.3517, 0.0]
  rpy_deg: [0.0, 0.0, 77.74]
  scale: 0.9
- class: wood_block
  xyz: [0.1235, 0.156, 0.0]
  rpy_deg: [0.0, 0.0, -33.02]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1679, 0.3568, 0.0]
  rpy_deg: [0.0, 0.0, -122.28]
  scale: 1.0
- class: mug
  xyz: [0.3398, 0.2329, 0.0]
  rpy_deg: [0.0, 0.0, 67.64]
  scale: 1.0
- class: mug
  xyz: [-0.3355, 0.3572, 0.0]
  rpy_deg: [0.0, 0.0, -115.76]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1006, 0.0653, 0.0]
  rpy_deg: [0.0, 0.0, 55.54]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2923, 0.1806, 0.0]
  rpy_deg: [0.0, 0.0, 123.18]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.238, 0.3431, 0.0]
  rpy_deg: [0.0, 0.0, 52.67]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2205, 0.1978, 0.0]
  rpy_deg: [0.0, 0.0, -117.53]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0757, 0.2555, 0.0]
  rpy_deg: [0.0, 0.0, 139.63]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1651, 0.1691, 0.0]
  rpy_deg: [-0.01, 0.0, 39.71]
  scale: 0.9
