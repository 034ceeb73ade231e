format: msdm-scene/1
name: dense_1000062
objects:
- class: windex_bottle
  xyz: [0.204, 0.3053, 0.0]
  rpy_deg: [0.0, 0.0, -176.54]
  scale: 1.1
- class: cracker_box
  xyz: [0.2852, 0.1539, 0.0]
  rpy_deg: [0.0, 0.0, 7.76]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1005, 0.1362, 0.0]
  rpy_deg: [0.0, 0.0, 67.77]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3382, 0.0899, 0.0]
  rpy_deg: [0.0, 0.0, 71.13]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2232, 0.0943, 0.0]
  rpy_deg: [0.0, 0.0, 74.64]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1365, 0.1505, 0.0]
  rpy_deg: [0.0, 0.0, 14.06]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0029, 0.2846, 0.0]
  rpy_deg: [0.0, 0.0, -116.92]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0609, 0.3612, 0.0]
  rpy_deg: [0.0, 0.0, 29.94]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1877, 0.1922, 0.0]
  rpy_deg: [0.0, 0.0, -141.26]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1556, 0.2746, 0.0]
  rpy_deg: [0.0, 0.01, -134.61]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.3076, 0.216, 0.0]
  rpy_deg: [0.0, 0.0, -96.14]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2297, 0.0734, 0.0]
  rpy_deg: [0.0, 0.0, 29.63]
  scale: 0.9
- class: mug
  xyz: [-0.0382, 0.2133, 0.0]
  rpy_deg: [0.0, 0.0, -150.3]
  scale: 0.9
- class: sugar_box
  xyz: [0.0973, 0.0495, 0.0]
  rpy_deg: [0.0, 0.0, -144.67]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.047, 0.1579, 0.0]
  rpy_deg: [0.0, 0.0, -85.81]
  scale: 1.0
- class: sugar_box
  xyz: [0.3286, 0.2805, 0.0]
  rpy_deg: [0.0, 0.0, 51.42]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2992, 0.3064, 0.0]
  rpy_deg: [0.0, 0.0, -105.74]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0046, 0.0813, 0.0]
  rpy_deg: [0.0, 0.0, 140.76]
  scale: 0.9
- class: chips_can
  xyz: [-0.1204, 0.0546, 0.0]
  rpy_deg: [0.0, 0.0, 33.06]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1074, 0.2492, 0.0]
  rpy_deg: [0.0, 0.0, -133.89]
  scale: 0.9
- class: chips_can
  xyz: [0.3562, 0.1813, 0.0]
  rpy_deg: [0.0, 0.0, -145.24]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0659, 0.3576, 0.0]
  rpy_deg: [0.0, 0.0, -49.08]
  scale: 1.0
