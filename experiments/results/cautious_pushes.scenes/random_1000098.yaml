format: msdm-scene/1
name: random_1000098
objects:
- class: tomato_soup_can
  xyz: [-0.2749, 0.1289, 0.0]
  rpy_deg: [0.0, 0.0, 52.39]
  scale: 1.1
- class: mug
  xyz: [-0.3471, 0.2922, 0.0]
  rpy_deg: [0.0, 0.0, -1.38]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2366, 0.1064, 0.0]
  rpy_deg: [0.0, 0.0, -8.58]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2534, 0.2828, 0.0]
  rpy_deg: [0.0, 0.0, -172.29]
  scale: 1.1
- class: chips_can
  xyz: [-0.2493, 0.2121, 0.0]
  rpy_deg: [0.0, 0.0, -38.31]
  scale: 1.0
- class: sugar_box
  xyz: [0.0511, 0.3206, 0.0]
  rpy_deg: [0.0, 0.0, -153.24]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1294, 0.2376, 0.033]
  rpy_deg: [132.28, 90.0, 97.61]
  scale: 1.1
- class: pudding_box
  xyz: [0.3155, 0.345, 0.0]
  rpy_deg: [0.0, 0.0, -117.46]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3587, 0.2336, 0.0]
  rpy_deg: [0.0, 0.0, 66.64]
  scale: 0.9
- class: mug
  xyz: [0.1337, 0.2426, 0.0]
  rpy_deg: [0.0, 0.0, 11.63]
  scale: 0.9
- class: chips_can
  xyz: [0.3271, 0.1657, 0.0]
  rpy_deg: [0.0, 0.0, 57.33]
  scale: 1.0
- class: master_chef_can
  xyz: [0.1253, 0.0664, 0.0]
  rpy_deg: [0.0, 0.0, -74.11]
  scale: 1.1
- class: wood_block
  xyz: [-0.1794, 0.3174, 0.0]
  rpy_deg: [0.0, 0.0, 103.99]
  scale: 1.1
- class: chips_can
  xyz: [-0.056, 0.3529, 0.0]
  rpy_deg: [0.0, 0.0, -41.19]
  scale: 1.0
