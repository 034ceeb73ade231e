format: msdm-scene/1
name: hard_6000076
objects:
- class: tuna_fish_can
  xyz: [0.3038, 0.2489, 0.0]
  rpy_deg: [0.0, 0.0, -8.91]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.184, 0.3141, 0.0]
  rpy_deg: [0.0, 0.01, 67.03]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1467, 0.104, 0.0]
  rpy_deg: [0.0, 0.0, -117.01]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.325, 0.3123, 0.0]
  rpy_deg: [0.0, 0.0, 128.02]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1892, 0.2979, 0.0]
  rpy_deg: [0.0, 0.0, -127.69]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2784, 0.1329, 0.0]
  rpy_deg: [0.0, 0.0, 166.65]
  scale: 1.1
- class: pudding_box
  xyz: [-0.013, 0.2911, 0.0]
  rpy_deg: [0.0, 0.0, 19.36]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2671, 0.2623, 0.0]
  rpy_deg: [0.0, 0.0, 127.66]
  scale: 1.0
- class: cracker_box
  xyz: [0.077, 0.0935, 0.0]
  rpy_deg: [0.0, 0.0, -156.17]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.319, 0.1341, 0.0]
  rpy_deg: [0.0, 0.0, -169.82]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2712, 0.3429, 0.0]
  rpy_deg: [0.0, 0.0, 47.81]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2386, 0.0434, 0.0]
  rpy_deg: [0.0, 0.0, 89.92]
  scale: 1.1
- class: chips_can
  xyz: [-0.0413, 0.1381, 0.0]
  rpy_deg: [0.0, 0.0, 138.03]
  scale: 1.1
- class: pudding_box
  xyz: [0.0964, 0.2548, 0.0]
  rpy_deg: [0.0, 0.0, 123.68]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0074, 0.3519, 0.0]
  rpy_deg: [0.0, 0.0, 54.73]
  scale: 1.0
- class: wood_block
  xyz: [0.1701, 0.1369, 0.0]
  rpy_deg: [0.0, 0.0, 21.88]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.103, 0.3365, 0.0]
  rpy_deg: [0.0, 0.0, -138.46]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1128, 0.3538, 0.0]
  rpy_deg: [0.0, 0.0, -113.86]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1147, 0.234, 0.0]
  rpy_deg: [0.0, 0.0, -121.22]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2584, 0.3492, 0.0]
  rpy_deg: [0.0, 0.0, -127.91]
  scale: 0.9
- class: chips_can
  xyz: [-0.0085, 0.0609, 0.0]
  rpy_deg: [0.0, 0.0, -66.04]
  scale: 0.9
- class: sugar_box
  xyz: [0.2695, 0.0441, 0.0]
  rpy_deg: [0.0, 0.0, -97.79]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3604, 0.3407, 0.0]
  rpy_deg: [0.0, 0.0, 4.69]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3481, 0.0528, 0.0]
  rpy_deg: [0.0, 0.0, 45.46]
  scale: 1.0
