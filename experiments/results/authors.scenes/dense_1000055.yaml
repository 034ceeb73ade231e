format: msdm-scene/1
name: dense_1000055
objects:
- class: bleach_cleanser
  xyz: [-0.2195, 0.067, 0.0]
  rpy_deg: [0.0, 0.0, 39.03]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1254, 0.3436, 0.0]
  rpy_deg: [0.0, 0.0, 51.71]
  scale: 0.9
- class: chips_can
  xyz: [-0.0842, 0.2744, 0.0]
  rpy_deg: [0.0, 0.0, -44.96]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3445, 0.1416, 0.0]
  rpy_deg: [0.0, 0.0, 58.52]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2855, 0.241, 0.0]
  rpy_deg: [0.0, 0.0, 146.34]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0601, 0.1062, 0.0]
  rpy_deg: [0.0, 0.0, 29.75]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2756, 0.3753, 0.0]
  rpy_deg: [0.0, 0.01, 95.3]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2135, 0.2954, 0.0]
  rpy_deg: [0.0, 0.0, 97.48]
  scale: 1.0
- class: pudding_box
  xyz: [0.1359, 0.2493, 0.0]
  rpy_deg: [0.0, 0.0, -125.7]
  scale: 1.1
- class: sugar_box
  xyz: [0.269, 0.1448, 0.0]
  rpy_deg: [0.0, 0.0, -57.98]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3375, 0.2147, 0.0]
  rpy_deg: [0.0, 0.0, 0.56]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2152, 0.3126, 0.0]
  rpy_deg: [0.0, 0.0, 160.16]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0566, 0.0696, 0.0]
  rpy_deg: [0.0, 0.0, 147.39]
  scale: 0.9
- class: wood_block
  xyz: [-0.1773, 0.1531, 0.0]
  rpy_deg: [0.0, 0.0, 52.34]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0167, 0.3464, 0.0]
  rpy_deg: [0.0, 0.0, 111.65]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3199, 0.349, 0.0]
  rpy_deg: [0.0, 0.0, 36.7]
  scale: 1.1
- class: wood_block
  xyz: [0.0477, 0.2153, 0.0]
  rpy_deg: [0.0, 0.0, -119.53]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2387, 0.0703, 0.0]
  rpy_deg: [0.0, 0.0, 91.56]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1513, 0.1161, 0.0]
  rpy_deg: [0.0, 0.01, -125.87]
  scale: 0.9
- class: chips_can
  xyz: [-0.3211, 0.0679, 0.0]
  rpy_deg: [0.0, 0.0, -10.19]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2583, 0.2087, 0.0]
  rpy_deg: [0.0, 0.0, -20.78]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3395, 0.3287, 0.0]
  rpy_deg: [0.0, 0.0, -143.83]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3217, 0.0444, 0.0]
  rpy_deg: [0.0, 0.0, 80.2]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2234, 0.1831, 0.0]
  rpy_deg: [0.0, 0.0, 39.81]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1441, 0.3387, 0.0]
  rpy_deg: [0.0, 0.0, -1.9]
  scale: 0.9
