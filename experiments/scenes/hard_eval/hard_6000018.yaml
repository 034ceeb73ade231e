format: msdm-scene/1
name: hard_6000018
objects:
- class: bleach_cleanser
  xyz: [0.0253, 0.0726, 0.0]
  rpy_deg: [0.0, 0.0, 17.22]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0802, 0.1144, 0.0]
  rpy_deg: [0.0, 0.0, -6.31]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3096, 0.0834, 0.0]
  rpy_deg: [0.0, 0.0, -127.32]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0484, 0.3176, 0.0]
  rpy_deg: [0.0, 0.0, -7.52]
  scale: 1.1
- class: wood_block
  xyz: [0.1803, 0.1211, 0.0]
  rpy_deg: [0.0, 0.0, -121.52]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2224, 0.1097, 0.0]
  rpy_deg: [0.0, 0.0, -140.91]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3257, 0.1028, 0.0]
  rpy_deg: [0.0, 0.0, 103.52]
  scale: 0.9
- class: sugar_box
  xyz: [0.289, 0.0399, 0.0]
  rpy_deg: [0.0, 0.01, -99.82]
  scale: 1.0
- class: sugar_box
  xyz: [0.0906, 0.1429, 0.0]
  rpy_deg: [0.0, 0.0, -5.64]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2082, 0.2829, 0.0]
  rpy_deg: [0.0, 0.0, -41.52]
  scale: 1.1
- class: chips_can
  xyz: [0.1328, 0.0439, 0.0]
  rpy_deg: [0.0, 0.0, -33.62]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2826, 0.2431, 0.0]
  rpy_deg: [0.0, 0.0, -43.15]
  scale: 0.9
- class: pudding_box
  xyz: [-0.332, 0.276, 0.0]
  rpy_deg: [0.0, 0.0, -25.52]
  scale: 1.0
- class: mug
  xyz: [-0.1844, 0.3048, 0.0]
  rpy_deg: [0.0, 0.0, 54.59]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0559, 0.2534, 0.0]
  rpy_deg: [0.0, 0.0, -88.58]
  scale: 1.1
- class: mug
  xyz: [0.3395, 0.2709, 0.0]
  rpy_deg: [0.0, 0.0, -67.45]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1437, 0.2991, 0.0]
  rpy_deg: [0.0, 0.01, 136.74]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2727, 0.3367, 0.0]
  rpy_deg: [0.0, -0.01, 50.0]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1297, 0.2504, 0.0]
  rpy_deg: [0.0, 0.0, -51.54]
  scale: 1.1
- class: pudding_box
  xyz: [0.0982, 0.346, 0.0]
  rpy_deg: [0.0, 0.0, 110.55]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3078, 0.3251, 0.0]
  rpy_deg: [0.0, 0.0, -52.79]
  scale: 1.0
- class: chips_can
  xyz: [-0.1615, 0.1294, 0.0]
  rpy_deg: [0.0, 0.0, 12.99]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1086, 0.3359, 0.0]
  rpy_deg: [0.0, 0.0, 11.76]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1404, 0.0484, 0.0]
  rpy_deg: [0.0, 0.0, -166.41]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2568, 0.2304, 0.0]
  rpy_deg: [0.0, 0.0, -96.27]
  scale: 0.9
