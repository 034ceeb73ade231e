format: msdm-scene/1
name: dense_1000082
objects:
- class: tomato_soup_can
  xyz: [0.2994, 0.3, 0.0]
  rpy_deg: [0.0, 0.0, 95.25]
  scale: 1.1
- class: sugar_box
  xyz: [0.2806, 0.1665, 0.0]
  rpy_deg: [0.0, 0.0, -153.35]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1537, 0.1049, 0.0]
  rpy_deg: [0.0, 0.0, 49.61]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2478, 0.2659, 0.0]
  rpy_deg: [0.0, 0.0, -149.28]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0441, 0.0407, 0.0]
  rpy_deg: [0.0, 0.0, -42.2]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0215, 0.1308, 0.0]
  rpy_deg: [0.0, 0.0, 31.08]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.3048, 0.1189, 0.0]
  rpy_deg: [0.0, 0.0, 8.5]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0674, 0.239, 0.0]
  rpy_deg: [0.0, 0.0, 172.65]
  scale: 1.1
- class: pudding_box
  xyz: [0.2572, 0.0557, 0.0]
  rpy_deg: [0.0, -0.01, 81.99]
  scale: 0.9
- class: wood_block
  xyz: [-0.1911, 0.1355, 0.0]
  rpy_deg: [0.0, 0.0, 31.12]
  scale: 1.1
- class: cracker_box
  xyz: [0.1449, 0.3163, 0.0]
  rpy_deg: [0.0, 0.0, -127.33]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0459, 0.3049, 0.0]
  rpy_deg: [0.0, 0.0, 127.84]
  scale: 1.0
- class: chips_can
  xyz: [-0.1037, 0.0538, 0.0]
  rpy_deg: [0.0, 0.0, -176.63]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1418, 0.3451, 0.0]
  rpy_deg: [0.0, 0.0, 69.1]
  scale: 0.9
- class: pudding_box
  xyz: [0.2982, 0.3607, 0.0]
  rpy_deg: [0.0, 0.0, 73.93]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3363, 0.0824, 0.0]
  rpy_deg: [0.0, 0.0, 49.37]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0852, 0.1297, 0.0]
  rpy_deg: [0.0, 0.0, -130.8]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3597, 0.3079, 0.0]
  rpy_deg: [0.0, 0.0, -5.45]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3498, 0.2327, 0.0]
  rpy_deg: [0.0, 0.0, 103.7]
  scale: 0.9
- class: chips_can
  xyz: [0.1502, 0.2179, 0.0]
  rpy_deg: [0.0, 0.0, -133.02]
  scale: 1.1
- class: mug
  xyz: [-0.0103, 0.2333, 0.0]
  rpy_deg: [0.0, 0.0, 62.81]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2373, 0.2266, 0.0]
  rpy_deg: [0.0, 0.0, -54.15]
  scale: 0.9
- class: chips_can
  xyz: [0.3536, 0.1739, 0.0]
  rpy_deg: [0.0, 0.0, -86.19]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3696, 0.0586, 0.0]
  rpy_deg: [-0.01, 0.0, 0.87]
  scale: 1.1
