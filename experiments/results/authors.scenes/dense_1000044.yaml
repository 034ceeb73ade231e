format: msdm-scene/1
name: dense_1000044
objects:
- class: tuna_fish_can
  xyz: [-0.2885, 0.0636, 0.0]
  rpy_deg: [0.0, 0.0, -79.6]
  scale: 1.1
- class: sugar_box
  xyz: [0.0279, 0.3288, 0.0]
  rpy_deg: [0.0, 0.0, 50.49]
  scale: 1.0
- class: sugar_box
  xyz: [-0.186, 0.2849, 0.0]
  rpy_deg: [0.0, 0.01, -101.88]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.078, 0.0859, 0.0]
  rpy_deg: [0.0, 0.0, 142.26]
  scale: 1.0
- class: mug
  xyz: [0.2232, 0.1616, 0.0]
  rpy_deg: [0.0, 0.0, 95.96]
  scale: 1.1
- class: chips_can
  xyz: [-0.1334, 0.1212, 0.0]
  rpy_deg: [0.0, 0.0, 17.21]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0589, 0.2221, 0.0]
  rpy_deg: [0.0, 0.0, -40.32]
  scale: 1.1
- class: chips_can
  xyz: [0.3171, 0.3336, 0.0]
  rpy_deg: [0.0, 0.0, 14.93]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0461, 0.2602, 0.0]
  rpy_deg: [0.0, 0.0, 127.64]
  scale: 0.9
- class: pudding_box
  xyz: [0.1323, 0.2897, 0.0]
  rpy_deg: [0.0, 0.0, -146.62]
  scale: 0.9
- class: sugar_box
  xyz: [0.2069, 0.3263, 0.0]
  rpy_deg: [0.0, 0.0, 10.87]
  scale: 1.0
- class: chips_can
  xyz: [0.3445, 0.0656, 0.0]
  rpy_deg: [0.0, 0.0, -175.95]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.3342, 0.2421, 0.0]
  rpy_deg: [0.0, 0.0, 17.75]
  scale: 1.1
- class: sugar_box
  xyz: [0.2576, 0.3411, 0.0]
  rpy_deg: [0.0, 0.0, -170.11]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0492, 0.1712, 0.0]
  rpy_deg: [0.0, 0.0, 5.34]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0323, 0.0762, 0.0]
  rpy_deg: [0.0, 0.0, 143.06]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2443, 0.0948, 0.0]
  rpy_deg: [0.0, 0.0, 113.48]
  scale: 0.9
- class: chips_can
  xyz: [-0.2318, 0.2058, 0.0]
  rpy_deg: [0.0, 0.0, -179.16]
  scale: 1.0
- class: pudding_box
  xyz: [0.289, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, 10.29]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1622, 0.3476, 0.0]
  rpy_deg: [0.0, 0.0, -104.17]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1368, 0.0417, 0.0]
  rpy_deg: [0.0, 0.0, 44.33]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2727, 0.334, 0.0]
  rpy_deg: [0.0, 0.0, -107.71]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1204, 0.219, 0.0]
  rpy_deg: [0.0, 0.0, -56.88]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1313, 0.1346, 0.0]
  rpy_deg: [0.0, 0.0, -178.43]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1753, 0.0473, 0.0]
  rpy_deg: [0.0, 0.0, 67.5]
  scale: 1.0
