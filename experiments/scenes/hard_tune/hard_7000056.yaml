format: msdm-scene/1
name: hard_7000056
objects:
- class: pudding_box
  xyz: [-0.0278, 0.2711, 0.0]
  rpy_deg: [0.0, 0.0, 156.29]
  scale: 1.1
- class: cracker_box
  xyz: [0.1025, 0.0947, 0.0]
  rpy_deg: [0.0, 0.0, 119.69]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0547, 0.2609, 0.0]
  rpy_deg: [0.0, 0.0, -175.77]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2252, 0.0947, 0.0]
  rpy_deg: [0.0, 0.0, -170.59]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.091, 0.0814, 0.0]
  rpy_deg: [0.0, 0.0, 172.58]
  scale: 1.1
- class: chips_can
  xyz: [0.2177, 0.1209, 0.0]
  rpy_deg: [0.0, 0.0, -36.33]
  scale: 0.9
- class: cracker_box
  xyz: [0.3178, 0.0988, 0.0]
  rpy_deg: [0.0, 0.0, -162.36]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3247, 0.1177, 0.0]
  rpy_deg: [0.0, 0.0, 122.14]
  scale: 0.9
- class: chips_can
  xyz: [-0.0009, 0.0439, 0.0]
  rpy_deg: [0.0, 0.0, -100.85]
  scale: 1.0
- class: sugar_box
  xyz: [0.028, 0.161, 0.0]
  rpy_deg: [0.0, 0.0, -91.16]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2979, 0.3029, 0.0]
  rpy_deg: [0.0, 0.0, -54.7]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2405, 0.2929, 0.0]
  rpy_deg: [0.0, 0.0, 76.67]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1591, 0.3272, 0.0]
  rpy_deg: [0.0, 0.0, -27.37]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0868, 0.3612, 0.0]
  rpy_deg: [0.0, 0.0, -1.12]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0927, 0.1677, 0.0]
  rpy_deg: [0.0, 0.0, -101.49]
  scale: 1.0
- class: sugar_box
  xyz: [0.1314, 0.05, 0.0]
  rpy_deg: [0.0, 0.0, 116.98]
  scale: 0.9
- class: pudding_box
  xyz: [0.192, 0.3435, 0.0]
  rpy_deg: [0.0, 0.0, -48.5]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.292, 0.2584, 0.0]
  rpy_deg: [0.0, 0.0, 112.94]
  scale: 1.1
- class: mug
  xyz: [-0.1305, 0.2525, 0.0]
  rpy_deg: [0.0, 0.0, 70.09]
  scale: 0.9
- class: gelatin_box
  xyz: [0.327, 0.2493, 0.0]
  rpy_deg: [0.0, 0.0, 166.68]
  scale: 0.9
- class: sugar_box
  xyz: [0.2325, 0.0473, 0.0]
  rpy_deg: [0.0, 0.0, -99.48]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3355, 0.0446, 0.0]
  rpy_deg: [0.0, 0.0, 94.61]
  scale: 1.0
- class: mug
  xyz: [-0.0763, 0.3424, 0.0]
  rpy_deg: [0.0, 0.0, -61.28]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1348, 0.2467, 0.0]
  rpy_deg: [0.0, 0.0, 51.69]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.3442, 0.3566, 0.0]
  rpy_deg: [0.0, 0.0, -152.24]
  scale: 0.9
