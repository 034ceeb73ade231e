format: msdm-scene/1
name: dense_1000000
objects:
- class: sugar_box
  xyz: [0.1524, 0.0533, 0.0]
  rpy_deg: [0.0, 0.0, 67.55]
  scale: 0.9
- class: wood_block
  xyz: [-0.0503, 0.2606, 0.0]
  rpy_deg: [0.0, 0.0, -44.77]
  scale: 1.0
- class: chips_can
  xyz: [-0.0516, 0.1222, 0.0]
  rpy_deg: [0.0, 0.0, 152.69]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2459, 0.2745, 0.0]
  rpy_deg: [0.0, 0.0, -0.99]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1611, 0.2531, 0.0]
  rpy_deg: [0.0, 0.0, -12.14]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3405, 0.1525, 0.0]
  rpy_deg: [0.0, 0.0, 72.29]
  scale: 1.0
- class: cracker_box
  xyz: [0.117, 0.1671, 0.0]
  rpy_deg: [0.0, -0.01, -110.91]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0001, 0.0576, 0.0]
  rpy_deg: [0.0, 0.0, -92.33]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2975, 0.2581, 0.0]
  rpy_deg: [0.0, 0.0, -114.06]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1411, 0.0952, 0.0]
  rpy_deg: [0.0, 0.0, 14.77]
  scale: 1.1
- class: mug
  xyz: [0.2618, 0.1103, 0.0]
  rpy_deg: [0.0, 0.0, -116.85]
  scale: 1.0
- class: wood_block
  xyz: [-0.1633, 0.3492, 0.0]
  rpy_deg: [0.0, 0.0, -9.68]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2525, 0.098, 0.0]
  rpy_deg: [0.0, 0.0, -44.34]
  scale: 0.9
- class: sugar_box
  xyz: [0.3361, 0.0635, 0.0]
  rpy_deg: [0.0, 0.01, 33.14]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1011, 0.3333, 0.0]
  rpy_deg: [0.0, 0.0, -149.97]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3415, 0.2852, 0.0]
  rpy_deg: [0.0, 0.0, -14.53]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0741, 0.1136, 0.0]
  rpy_deg: [0.0, 0.0, -121.66]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3124, 0.351, 0.0]
  rpy_deg: [0.0, 0.0, -60.63]
  scale: 0.9
- class: chips_can
  xyz: [0.3541, 0.1629, 0.0]
  rpy_deg: [0.0, 0.0, -72.39]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1056, 0.2485, 0.0]
  rpy_deg: [0.0, 0.0, -134.2]
  scale: 0.9
- class: mug
  xyz: [-0.3441, 0.0664, 0.0]
  rpy_deg: [0.0, 0.0, -60.65]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2412, 0.3596, 0.0]
  rpy_deg: [0.01, 0.0, -121.81]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0153, 0.345, 0.0]
  rpy_deg: [0.0, 0.0, -10.93]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2153, 0.184, 0.0]
  rpy_deg: [0.0, 0.0, 81.74]
  scale: 1.1
- class: sugar_box
  xyz: [0.0439, 0.2833, 0.0]
  rpy_deg: [0.0, 0.0, -19.18]
  scale: 0.9
