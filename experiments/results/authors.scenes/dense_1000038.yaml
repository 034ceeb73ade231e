format: msdm-scene/1
name: dense_1000038
objects:
- class: tuna_fish_can
  xyz: [0.2024, 0.0628, 0.0]
  rpy_deg: [0.0, 0.0, -71.28]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1799, 0.124, 0.0]
  rpy_deg: [0.0, 0.0, 70.98]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3382, 0.2456, 0.0]
  rpy_deg: [0.0, 0.0, -143.44]
  scale: 1.0
- class: sugar_box
  xyz: [0.0911, 0.1625, 0.0]
  rpy_deg: [0.0, 0.0, -59.82]
  scale: 1.1
- class: mug
  xyz: [0.0758, 0.3045, 0.0]
  rpy_deg: [0.0, 0.0, 37.72]
  scale: 1.0
- class: mug
  xyz: [0.2353, 0.3145, 0.0]
  rpy_deg: [0.0, 0.0, -68.19]
  scale: 1.0
- class: pudding_box
  xyz: [0.1757, 0.292, 0.0]
  rpy_deg: [0.0, 0.0, 14.81]
  scale: 1.0
- class: sugar_box
  xyz: [0.3303, 0.2721, 0.0]
  rpy_deg: [0.0, 0.0, 136.62]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0164, 0.2007, 0.0]
  rpy_deg: [0.0, 0.0, -150.06]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2545, 0.0439, 0.0]
  rpy_deg: [0.0, 0.0, 147.9]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0364, 0.3198, 0.0]
  rpy_deg: [0.0, 0.0, -159.98]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1333, 0.2891, 0.0]
  rpy_deg: [0.0, 0.0, 49.28]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3235, 0.1456, 0.0]
  rpy_deg: [0.0, 0.0, -98.83]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0038, 0.1003, 0.0]
  rpy_deg: [0.0, 0.0, 136.87]
  scale: 1.1
- class: wood_block
  xyz: [-0.237, 0.2678, 0.0]
  rpy_deg: [0.0, 0.0, -160.98]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1977, 0.1465, 0.0]
  rpy_deg: [0.0, 0.0, 112.88]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0794, 0.0613, 0.0]
  rpy_deg: [0.0, 0.0, -30.95]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2701, 0.3314, 0.0]
  rpy_deg: [0.0, 0.0, 100.25]
  scale: 1.0
- class: mug
  xyz: [0.3327, 0.0456, 0.0]
  rpy_deg: [0.0, 0.0, 157.07]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1207, 0.1937, 0.0]
  rpy_deg: [0.0, 0.0, -64.63]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3375, 0.0905, 0.0]
  rpy_deg: [0.0, 0.0, -120.22]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0209, 0.3558, 0.0]
  rpy_deg: [0.0, 0.0, -168.79]
  scale: 0.9
- class: sugar_box
  xyz: [0.3247, 0.3559, 0.0]
  rpy_deg: [0.0, 0.0, -110.44]
  scale: 0.9
- class: chips_can
  xyz: [-0.3096, 0.1467, 0.0]
  rpy_deg: [0.0, 0.0, -61.51]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1586, 0.2141, 0.0]
  rpy_deg: [0.0, 0.0, -130.23]
  scale: 1.0
