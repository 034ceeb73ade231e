format: msdm-scene/1
name: hard_7000186
objects:
- class: mug
  xyz: [0.2532, 0.3148, 0.0]
  rpy_deg: [0.0, 0.0, -85.21]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2603, 0.2569, 0.0]
  rpy_deg: [0.0, 0.0, 137.22]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0515, 0.2301, 0.0]
  rpy_deg: [0.0, 0.0, -30.92]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0941, 0.1444, 0.0]
  rpy_deg: [0.0, 0.0, -30.58]
  scale: 0.9
- class: pudding_box
  xyz: [0.0385, 0.2662, 0.0]
  rpy_deg: [0.0, 0.0, 6.1]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2277, 0.1215, 0.0]
  rpy_deg: [0.0, -0.01, -68.02]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.306, 0.0907, 0.0]
  rpy_deg: [0.0, 0.0, -120.67]
  scale: 1.0
- class: sugar_box
  xyz: [0.2024, 0.1308, 0.0]
  rpy_deg: [0.0, 0.0, -58.99]
  scale: 0.9
- class: cracker_box
  xyz: [0.0053, 0.1007, 0.0]
  rpy_deg: [0.0, 0.0, 170.17]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.1413, 0.0684, 0.0]
  rpy_deg: [0.0, 0.0, -75.29]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3292, 0.3033, 0.0]
  rpy_deg: [0.0, 0.0, 94.56]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3242, 0.0788, 0.0]
  rpy_deg: [0.0, 0.0, -165.58]
  scale: 1.1
- class: chips_can
  xyz: [0.0756, 0.0535, 0.0]
  rpy_deg: [0.0, 0.0, -5.06]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1387, 0.3191, 0.0]
  rpy_deg: [0.0, 0.0, -6.35]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.054, 0.3328, 0.0]
  rpy_deg: [0.0, 0.0, 161.82]
  scale: 0.9
- class: mug
  xyz: [-0.1375, 0.3026, 0.0]
  rpy_deg: [0.0, 0.0, -68.78]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1976, 0.2828, 0.0]
  rpy_deg: [-0.01, 0.0, -179.29]
  scale: 1.1
- class: mug
  xyz: [0.3325, 0.2692, 0.0]
  rpy_deg: [0.0, 0.0, 29.56]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1744, 0.0454, 0.0]
  rpy_deg: [0.0, 0.0, -89.96]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3618, 0.3493, 0.0]
  rpy_deg: [0.0, 0.0, -102.15]
  scale: 1.0
- class: wood_block
  xyz: [-0.0714, 0.1514, 0.0]
  rpy_deg: [0.0, 0.0, -103.2]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2257, 0.3223, 0.0]
  rpy_deg: [0.0, 0.0, 170.63]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3411, 0.1593, 0.0]
  rpy_deg: [0.0, 0.0, 74.78]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0134, 0.3596, 0.0]
  rpy_deg: [0.0, 0.0, 49.28]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0814, 0.3442, 0.0]
  rpy_deg: [0.0, 0.0, -99.98]
  scale: 0.9
