format: msdm-scene/1
name: dense_1000046
objects:
- class: tuna_fish_can
  xyz: [0.0046, 0.094, 0.0]
  rpy_deg: [0.0, 0.0, -153.21]
  scale: 1.0
- class: wood_block
  xyz: [0.1322, 0.3357, 0.0]
  rpy_deg: [0.0, 0.0, -51.73]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2354, 0.2152, 0.0]
  rpy_deg: [0.0, 0.0, 57.53]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0915, 0.215, 0.0]
  rpy_deg: [0.0, 0.0, 125.8]
  scale: 1.1
- class: mug
  xyz: [0.0081, 0.333, 0.0]
  rpy_deg: [0.0, 0.0, 158.86]
  scale: 0.9
- class: wood_block
  xyz: [0.3087, 0.2636, 0.0]
  rpy_deg: [0.0, 0.0, -67.86]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1275, 0.0659, 0.0]
  rpy_deg: [0.0, 0.0, 110.55]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2677, 0.3563, 0.0]
  rpy_deg: [0.0, 0.01, 97.62]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2572, 0.0764, 0.0]
  rpy_deg: [0.0, 0.0, -80.37]
  scale: 1.0
- class: cracker_box
  xyz: [0.2146, 0.0849, 0.0]
  rpy_deg: [0.0, 0.0, 77.3]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3159, 0.2246, 0.0]
  rpy_deg: [0.0, 0.0, -59.8]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2228, 0.1828, 0.0]
  rpy_deg: [0.0, 0.0, 16.43]
  scale: 0.9
- class: chips_can
  xyz: [0.0664, 0.2573, 0.0]
  rpy_deg: [0.0, 0.0, 34.21]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1635, 0.2802, 0.0]
  rpy_deg: [0.0, 0.0, 44.26]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2477, 0.3524, 0.0]
  rpy_deg: [0.0, 0.0, 51.9]
  scale: 1.0
- class: mug
  xyz: [0.0362, 0.1707, 0.0]
  rpy_deg: [0.0, 0.0, 39.18]
  scale: 0.9
- class: mug
  xyz: [-0.0973, 0.3362, 0.0]
  rpy_deg: [0.0, 0.0, 45.35]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1427, 0.1199, 0.0]
  rpy_deg: [0.0, 0.01, -80.86]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.3494, 0.1047, 0.0]
  rpy_deg: [0.0, 0.0, 174.79]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1159, 0.1762, 0.0]
  rpy_deg: [0.0, 0.0, -18.81]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.336, 0.3026, 0.0]
  rpy_deg: [0.0, 0.0, 39.72]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3026, 0.1536, 0.0]
  rpy_deg: [0.0, 0.0, -70.66]
  scale: 1.0
- class: pudding_box
  xyz: [0.0933, 0.0756, 0.0]
  rpy_deg: [0.0, 0.0, -147.55]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2254, 0.1548, 0.0]
  rpy_deg: [0.0, 0.0, 145.98]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3544, 0.0773, 0.0]
  rpy_deg: [-0.01, 0.0, 32.84]
  scale: 0.9
