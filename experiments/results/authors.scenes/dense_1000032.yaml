format: msdm-scene/1
name: dense_1000032
objects:
- class: cracker_box
  xyz: [-0.0804, 0.1035, 0.0]
  rpy_deg: [0.0, 0.0, 91.45]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0071, 0.2373, 0.0]
  rpy_deg: [0.0, -0.01, -102.29]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2451, 0.2959, 0.0]
  rpy_deg: [0.0, 0.0, -6.93]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1597, 0.2686, 0.0]
  rpy_deg: [0.0, 0.0, 115.09]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2316, 0.151, 0.0]
  rpy_deg: [0.0, 0.0, -158.73]
  scale: 1.0
- class: chips_can
  xyz: [0.0902, 0.3052, 0.0]
  rpy_deg: [0.0, 0.0, 1.88]
  scale: 1.0
- class: mug
  xyz: [0.1248, 0.0894, 0.0]
  rpy_deg: [0.0, 0.0, 107.49]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1422, 0.2082, 0.0]
  rpy_deg: [0.0, 0.0, -106.87]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.252, 0.058, 0.0]
  rpy_deg: [0.0, 0.0, -117.23]
  scale: 0.9
- class: wood_block
  xyz: [-0.3406, 0.1848, 0.0]
  rpy_deg: [0.0, 0.0, -130.22]
  scale: 0.9
- class: chips_can
  xyz: [0.326, 0.3484, 0.0]
  rpy_deg: [0.0, 0.0, 90.07]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2117, 0.1189, 0.0]
  rpy_deg: [0.0, 0.0, -103.77]
  scale: 1.0
- class: wood_block
  xyz: [-0.3115, 0.327, 0.0]
  rpy_deg: [0.0, 0.0, 26.63]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1599, 0.3159, 0.0]
  rpy_deg: [0.01, 0.0, -153.38]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3472, 0.0879, 0.0]
  rpy_deg: [0.0, 0.0, -145.86]
  scale: 1.1
- class: windex_bottle
  xyz: [0.3142, 0.1666, 0.0]
  rpy_deg: [0.0, 0.0, 110.89]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0369, 0.1222, 0.0]
  rpy_deg: [0.0, 0.0, -106.88]
  scale: 1.0
- class: mug
  xyz: [-0.0523, 0.3339, 0.0]
  rpy_deg: [0.0, 0.0, -4.99]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3454, 0.07, 0.0]
  rpy_deg: [0.0, 0.0, -156.69]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2741, 0.2306, 0.0]
  rpy_deg: [0.0, 0.0, 159.83]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0918, 0.1818, 0.0]
  rpy_deg: [0.0, 0.0, -90.17]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2697, 0.0603, 0.0]
  rpy_deg: [0.0, 0.0, -70.05]
  scale: 1.0
