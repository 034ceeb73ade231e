format: msdm-scene/1
name: dense_1000016
objects:
- class: tuna_fish_can
  xyz: [-0.3415, 0.1399, 0.0]
  rpy_deg: [0.0, 0.0, -124.41]
  scale: 1.0
- class: mug
  xyz: [0.2769, 0.1705, 0.0]
  rpy_deg: [0.0, 0.0, 23.2]
  scale: 1.1
- class: mug
  xyz: [0.0842, 0.1381, 0.0]
  rpy_deg: [0.0, 0.0, 100.4]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2323, 0.2567, 0.0]
  rpy_deg: [0.0, 0.0, -140.56]
  scale: 0.9
- class: chips_can
  xyz: [-0.1558, 0.1347, 0.0]
  rpy_deg: [0.0, 0.0, 67.89]
  scale: 1.0
- class: mug
  xyz: [-0.2565, 0.2098, 0.0]
  rpy_deg: [0.0, 0.0, 23.63]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0555, 0.1097, 0.0]
  rpy_deg: [0.0, 0.0, 78.67]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0268, 0.3074, 0.0]
  rpy_deg: [0.0, 0.0, 144.06]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2842, 0.0568, 0.0]
  rpy_deg: [0.0, 0.0, 9.92]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0798, 0.2871, 0.0]
  rpy_deg: [0.0, 0.0, -92.87]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1589, 0.0767, 0.0]
  rpy_deg: [0.0, 0.0, -36.93]
  scale: 1.0
- class: wood_block
  xyz: [-0.1568, 0.254, 0.0]
  rpy_deg: [0.0, 0.0, 10.93]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3254, 0.2924, 0.0]
  rpy_deg: [0.0, 0.0, 144.4]
  scale: 1.0
- class: wood_block
  xyz: [-0.3123, 0.3256, 0.0]
  rpy_deg: [0.0, 0.0, 9.0]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2495, 0.3478, 0.0]
  rpy_deg: [0.0, 0.0, 137.29]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0512, 0.0574, 0.0]
  rpy_deg: [0.0, 0.0, -51.04]
  scale: 1.0
- class: wood_block
  xyz: [-0.2378, 0.0672, 0.0]
  rpy_deg: [0.0, 0.0, 177.69]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0214, 0.1874, 0.0]
  rpy_deg: [0.0, 0.0, 41.11]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3374, 0.0605, 0.0]
  rpy_deg: [0.0, 0.0, -113.41]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1603, 0.349, 0.0]
  rpy_deg: [0.0, 0.0, -134.75]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1948, 0.1525, 0.0]
  rpy_deg: [0.0, 0.0, 45.98]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0969, 0.3632, 0.0]
  rpy_deg: [0.0, 0.0, 90.34]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1265, 0.0464, 0.0]
  rpy_deg: [0.0, 0.0, 104.06]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1616, 0.2236, 0.0]
  rpy_deg: [0.0, 0.0, 156.48]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.081, 0.3464, 0.0]
  rpy_deg: [0.0, 0.0, 79.16]
  scale: 0.9
