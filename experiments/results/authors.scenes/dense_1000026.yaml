format: msdm-scene/1
name: dense_1000026
objects:
- class: tuna_fish_can
  xyz: [-0.2788, 0.1337, 0.0]
  rpy_deg: [0.0, 0.0, 49.07]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2828, 0.3216, 0.0]
  rpy_deg: [0.0, 0.0, -153.45]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1482, 0.1512, 0.0]
  rpy_deg: [0.0, 0.0, 54.31]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1391, 0.1898, 0.0]
  rpy_deg: [0.0, 0.0, -122.7]
  scale: 0.9
- class: cracker_box
  xyz: [0.2955, 0.1926, 0.0]
  rpy_deg: [0.0, 0.0, -7.73]
  scale: 1.1
- class: mug
  xyz: [-0.3482, 0.0704, 0.0]
  rpy_deg: [0.0, 0.0, -39.98]
  scale: 1.1
- class: mug
  xyz: [0.0826, 0.0718, 0.0]
  rpy_deg: [0.0, 0.0, 112.21]
  scale: 1.1
- class: chips_can
  xyz: [-0.0089, 0.0481, 0.0]
  rpy_deg: [0.0, 0.0, -52.63]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2041, 0.1462, 0.0]
  rpy_deg: [-0.01, 0.0, 31.59]
  scale: 1.1
- class: mug
  xyz: [-0.0369, 0.2184, 0.0]
  rpy_deg: [0.0, 0.0, 170.86]
  scale: 1.1
- class: chips_can
  xyz: [0.0286, 0.2886, 0.0]
  rpy_deg: [0.0, 0.0, 49.14]
  scale: 1.0
- class: sugar_box
  xyz: [0.2139, 0.3215, 0.0]
  rpy_deg: [0.0, -0.01, -35.78]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1116, 0.0976, 0.0]
  rpy_deg: [0.0, 0.0, 138.83]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.218, 0.2431, 0.0]
  rpy_deg: [0.0, 0.0, -146.88]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3558, 0.2748, 0.0]
  rpy_deg: [0.0, 0.0, -168.87]
  scale: 0.9
- class: mug
  xyz: [-0.0723, 0.3213, 0.0]
  rpy_deg: [0.0, 0.0, 13.42]
  scale: 1.0
- class: gelatin_box
  xyz: [0.175, 0.0465, 0.0]
  rpy_deg: [0.0, 0.0, 109.69]
  scale: 0.9
- class: mug
  xyz: [-0.3053, 0.215, 0.0]
  rpy_deg: [0.0, 0.0, 176.81]
  scale: 0.9
- class: chips_can
  xyz: [0.3451, 0.0429, 0.0]
  rpy_deg: [0.0, 0.0, -114.28]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1741, 0.3228, 0.0]
  rpy_deg: [0.0, 0.0, -179.54]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3227, 0.3435, 0.0]
  rpy_deg: [0.0, 0.0, -83.0]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.11, 0.3281, 0.0]
  rpy_deg: [0.0, 0.0, -174.71]
  scale: 0.9
- class: pudding_box
  xyz: [0.1308, 0.2458, 0.0]
  rpy_deg: [0.0, 0.0, -74.68]
  scale: 1.0
