format: msdm-scene/1
name: dense_1000029
objects:
- class: windex_bottle
  xyz: [-0.1888, 0.1079, 0.0]
  rpy_deg: [0.0, 0.0, 35.84]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3218, 0.1657, 0.0]
  rpy_deg: [0.0, 0.0, 42.53]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0788, 0.1831, 0.0]
  rpy_deg: [0.0, 0.0, -88.8]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1691, 0.0676, 0.0]
  rpy_deg: [0.0, 0.0, -81.82]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2787, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, 91.81]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1457, 0.3095, 0.0]
  rpy_deg: [-0.01, 0.0, -4.07]
  scale: 1.1
- class: mug
  xyz: [-0.146, 0.3083, 0.0]
  rpy_deg: [0.0, 0.0, -14.57]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3008, 0.2048, 0.0]
  rpy_deg: [0.0, 0.0, -166.35]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0106, 0.2894, 0.0]
  rpy_deg: [0.0, 0.0, 110.48]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3083, 0.0558, 0.0]
  rpy_deg: [0.0, 0.0, -59.57]
  scale: 1.1
- class: chips_can
  xyz: [0.3166, 0.3568, 0.0]
  rpy_deg: [0.0, 0.0, -156.3]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1762, 0.1504, 0.0]
  rpy_deg: [0.0, 0.01, 79.36]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0397, 0.0707, 0.0]
  rpy_deg: [0.0, 0.0, -21.89]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1956, 0.2397, 0.0]
  rpy_deg: [0.0, 0.0, 175.04]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0342, 0.2366, 0.0]
  rpy_deg: [0.0, -0.01, -127.14]
  scale: 1.0
- class: chips_can
  xyz: [-0.2105, 0.2648, 0.0]
  rpy_deg: [0.0, 0.0, 154.2]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2702, 0.0454, 0.0]
  rpy_deg: [0.0, 0.0, -71.94]
  scale: 0.9
- class: gelatin_box
  xyz: [0.358, 0.2671, 0.0]
  rpy_deg: [0.0, 0.0, 25.23]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3542, 0.1039, 0.0]
  rpy_deg: [0.0, 0.0, 115.44]
  scale: 0.9
- class: wood_block
  xyz: [0.0743, 0.1923, 0.0]
  rpy_deg: [0.0, 0.0, 3.08]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0703, 0.3502, 0.0]
  rpy_deg: [0.0, 0.0, 68.11]
  scale: 1.1
- class: mug
  xyz: [0.0408, 0.0511, 0.0]
  rpy_deg: [0.0, 0.0, -144.24]
  scale: 1.0
- class: sugar_box
  xyz: [0.1023, 0.3326, 0.0]
  rpy_deg: [0.0, 0.0, -10.78]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2487, 0.1929, 0.0]
  rpy_deg: [0.0, 0.0, 83.11]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3538, 0.2632, 0.0]
  rpy_deg: [0.0, 0.0, -128.9]
  scale: 1.1
