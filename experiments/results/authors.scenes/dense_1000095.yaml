format: msdm-scene/1
name: dense_1000095
objects:
- class: mustard_bottle
  xyz: [-0.2807, 0.3225, 0.0]
  rpy_deg: [0.0, 0.0, -68.87]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1693, 0.3359, 0.0]
  rpy_deg: [0.0, 0.0, 166.58]
  scale: 0.9
- class: pudding_box
  xyz: [0.0993, 0.0755, 0.0]
  rpy_deg: [0.0, 0.0, 171.81]
  scale: 0.9
- class: chips_can
  xyz: [0.1963, 0.2295, 0.0]
  rpy_deg: [0.0, 0.0, -96.52]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2764, 0.0911, 0.0]
  rpy_deg: [0.0, 0.0, 115.51]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1648, 0.236, 0.0]
  rpy_deg: [0.0, 0.0, -96.54]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0807, 0.0703, 0.0]
  rpy_deg: [0.0, 0.0, -135.27]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3138, 0.0761, 0.0]
  rpy_deg: [-0.01, 0.0, -61.82]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0633, 0.1802, 0.0]
  rpy_deg: [0.0, 0.0, -57.07]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1614, 0.0862, 0.0]
  rpy_deg: [-0.01, 0.01, 179.38]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0995, 0.304, 0.0]
  rpy_deg: [0.0, 0.0, -62.95]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2596, 0.1546, 0.0]
  rpy_deg: [0.0, 0.0, -168.27]
  scale: 1.0
- class: wood_block
  xyz: [0.0523, 0.2189, 0.0]
  rpy_deg: [0.0, 0.0, 113.52]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3415, 0.2319, 0.0]
  rpy_deg: [0.0, 0.0, 152.05]
  scale: 1.0
- class: pudding_box
  xyz: [-0.012, 0.3368, 0.0]
  rpy_deg: [0.0, 0.0, 67.5]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.007, 0.0967, 0.0]
  rpy_deg: [0.0, 0.0, 141.95]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2914, 0.319, 0.0]
  rpy_deg: [0.0, 0.0, -54.4]
  scale: 0.9
- class: chips_can
  xyz: [-0.2659, 0.2253, 0.0]
  rpy_deg: [0.0, 0.0, -135.71]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3649, 0.2496, 0.0]
  rpy_deg: [0.0, 0.0, 63.44]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1857, 0.3373, 0.0]
  rpy_deg: [0.0, 0.0, -14.04]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1198, 0.0339, 0.0]
  rpy_deg: [0.0, 0.0, -110.42]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1855, 0.0879, 0.0]
  rpy_deg: [0.0, 0.01, -39.11]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3471, 0.1496, 0.0]
  rpy_deg: [0.0, 0.0, 166.29]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0893, 0.3364, 0.0]
  rpy_deg: [0.0, 0.0, 35.87]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2037, 0.0274, 0.0]
  rpy_deg: [0.0, 0.0, 97.83]
  scale: 1.1
