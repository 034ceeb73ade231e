format: msdm-scene/1
name: random_1000087
objects:
- class: gelatin_box
  xyz: [-0.1705, 0.1374, 0.0]
  rpy_deg: [0.0, 0.0, 160.26]
  scale: 0.9
- class: wood_block
  xyz: [0.1286, 0.2639, 0.0382]
  rpy_deg: [-114.16, 90.0, 103.62]
  scale: 0.9
- class: gelatin_box
  xyz: [0.213, 0.3239, 0.0154]
  rpy_deg: [159.74, 89.99, 133.43]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1597, 0.1563, 0.0]
  rpy_deg: [0.0, 0.0, -98.81]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1851, 0.3266, 0.0]
  rpy_deg: [0.0, 0.0, 104.34]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0266, 0.3091, 0.0]
  rpy_deg: [0.0, 0.0, 176.41]
  scale: 0.9
- class: pudding_box
  xyz: [-0.325, 0.162, 0.0]
  rpy_deg: [0.0, 0.0, 175.5]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2593, 0.1666, 0.0]
  rpy_deg: [0.0, 0.0, 133.08]
  scale: 1.0
- class: wood_block
  xyz: [-0.095, 0.1141, 0.0]
  rpy_deg: [0.0, 0.0, -21.18]
  scale: 0.9
- class: sugar_box
  xyz: [0.1464, 0.3239, 0.0]
  rpy_deg: [0.0, 0.0, 151.97]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1956, 0.0578, 0.0]
  rpy_deg: [0.0, 0.0, -8.52]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1038, 0.0598, 0.0]
  rpy_deg: [0.0, 0.0, 76.87]
  scale: 1.0
- class: chips_can
  xyz: [0.3146, 0.0601, 0.0]
  rpy_deg: [0.0, 0.0, 112.01]
  scale: 1.0
- class: chips_can
  xyz: [-0.3245, 0.3192, 0.0]
  rpy_deg: [0.0, 0.0, -74.66]
  scale: 0.9
