format: msdm-scene/1
name: dense_1000085
objects:
- class: chips_can
  xyz: [-0.0922, 0.1658, 0.0]
  rpy_deg: [0.0, 0.0, 77.05]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1071, 0.068, 0.0]
  rpy_deg: [0.0, 0.0, -165.3]
  scale: 1.0
- class: mug
  xyz: [-0.339, 0.1904, 0.0]
  rpy_deg: [0.0, 0.0, 106.36]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2199, 0.2381, 0.0]
  rpy_deg: [0.0, 0.0, -105.4]
  scale: 1.1
- class: cracker_box
  xyz: [0.1724, 0.28, 0.0]
  rpy_deg: [0.0, 0.01, -67.73]
  scale: 0.9
- class: sugar_box
  xyz: [-0.192, 0.1176, 0.0]
  rpy_deg: [0.0, 0.0, -31.97]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3366, 0.1776, 0.0]
  rpy_deg: [0.0, 0.0, 17.66]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0567, 0.3498, 0.0]
  rpy_deg: [0.0, 0.0, 23.23]
  scale: 0.9
- class: wood_block
  xyz: [0.2012, 0.1088, 0.0]
  rpy_deg: [0.0, 0.0, -40.29]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2694, 0.0667, 0.0]
  rpy_deg: [0.0, 0.0, -112.72]
  scale: 0.9
- class: mug
  xyz: [-0.0468, 0.2825, 0.0]
  rpy_deg: [0.0, 0.0, -73.77]
  scale: 1.1
- class: wood_block
  xyz: [0.018, 0.068, 0.0]
  rpy_deg: [0.0, 0.0, 87.93]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3272, 0.3286, 0.0]
  rpy_deg: [0.0, 0.0, 169.21]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1405, 0.31, 0.0]
  rpy_deg: [0.0, 0.0, -32.05]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0288, 0.2039, 0.0]
  rpy_deg: [0.0, 0.0, -7.54]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3021, 0.3234, 0.0]
  rpy_deg: [0.0, 0.0, -79.9]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.3203, 0.0898, 0.0]
  rpy_deg: [0.0, 0.0, 18.1]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1907, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 152.53]
  scale: 1.1
- class: mug
  xyz: [0.2298, 0.2114, 0.0]
  rpy_deg: [0.0, 0.0, -17.77]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3318, 0.0579, 0.0]
  rpy_deg: [0.0, 0.0, -46.53]
  scale: 1.0
- class: pudding_box
  xyz: [0.0484, 0.2557, 0.0]
  rpy_deg: [0.0, 0.0, -112.96]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1178, 0.1832, 0.0]
  rpy_deg: [0.0, 0.01, 97.94]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2426, 0.1609, 0.0]
  rpy_deg: [0.0, 0.0, 30.65]
  scale: 0.9
- class: pudding_box
  xyz: [0.1166, 0.0868, 0.0]
  rpy_deg: [0.0, 0.0, -17.2]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1348, 0.3521, 0.0]
  rpy_deg: [0.0, 0.0, -108.66]
  scale: 1.0
