format: msdm-scene/1
name: dense_1000040
objects:
- class: wood_block
  xyz: [-0.3413, 0.2529, 0.0]
  rpy_deg: [0.0, 0.0, 115.61]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1586, 0.1488, 0.0]
  rpy_deg: [0.0, 0.0, -108.69]
  scale: 0.9
- class: sugar_box
  xyz: [0.0702, 0.1254, 0.0]
  rpy_deg: [0.0, 0.0, -174.47]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2697, 0.2774, 0.0]
  rpy_deg: [0.0, 0.0, -147.34]
  scale: 0.9
- class: cracker_box
  xyz: [-0.099, 0.1564, 0.0]
  rpy_deg: [0.0, 0.0, 1.15]
  scale: 1.1
- class: chips_can
  xyz: [-0.019, 0.1004, 0.0]
  rpy_deg: [0.0, 0.0, 145.47]
  scale: 1.0
- class: wood_block
  xyz: [0.0794, 0.2426, 0.0]
  rpy_deg: [0.0, 0.0, -57.9]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2357, 0.2146, 0.0]
  rpy_deg: [0.0, 0.0, 122.62]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3349, 0.3371, 0.0]
  rpy_deg: [0.0, 0.0, -39.31]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3258, 0.1681, 0.0]
  rpy_deg: [0.0, 0.0, 113.75]
  scale: 0.9
- class: windex_bottle
  xyz: [0.3359, 0.0914, 0.0]
  rpy_deg: [0.0, 0.0, 2.49]
  scale: 1.0
- class: mug
  xyz: [0.2884, 0.2363, 0.0]
  rpy_deg: [0.0, 0.0, 138.56]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2263, 0.3167, 0.0]
  rpy_deg: [0.0, 0.0, 101.64]
  scale: 1.0
- class: pudding_box
  xyz: [-0.122, 0.0343, 0.0]
  rpy_deg: [0.0, 0.0, -88.58]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.013, 0.2782, 0.0]
  rpy_deg: [0.0, 0.0, 156.17]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1804, 0.3114, 0.0]
  rpy_deg: [0.0, 0.0, -34.95]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2993, 0.0399, 0.0]
  rpy_deg: [0.0, 0.0, 81.54]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1937, 0.1161, 0.0]
  rpy_deg: [0.0, 0.0, -87.26]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2293, 0.3606, 0.0]
  rpy_deg: [0.0, 0.0, -79.91]
  scale: 0.9
- class: chips_can
  xyz: [0.2273, 0.1072, 0.0]
  rpy_deg: [0.0, 0.0, 21.12]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0416, 0.3596, 0.0]
  rpy_deg: [0.0, 0.0, -89.02]
  scale: 1.0
- class: pudding_box
  xyz: [0.1511, 0.0715, 0.0]
  rpy_deg: [0.0, 0.0, 73.02]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2146, 0.2181, 0.0]
  rpy_deg: [0.0, 0.0, 173.0]
  scale: 1.1
- class: sugar_box
  xyz: [0.0836, 0.3448, 0.0]
  rpy_deg: [0.0, 0.0, -30.48]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2942, 0.0969, 0.0]
  rpy_deg: [0.0, 0.0, -19.07]
  scale: 0.9
