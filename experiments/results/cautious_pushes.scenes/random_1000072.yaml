format: msdm-scene/1
name: random_1000072
objects:
- class: mustard_bottle
  xyz: [0.1897, 0.3309, 0.0]
  rpy_deg: [0.0, 0.0, 151.75]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0547, 0.2558, 0.0]
  rpy_deg: [0.0, 0.0, -27.9]
  scale: 1.1
- class: windex_bottle
  xyz: [0.3144, 0.3013, 0.0]
  rpy_deg: [0.0, 0.0, 170.29]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1662, 0.3144, 0.0]
  rpy_deg: [0.0, 0.01, 75.84]
  scale: 1.1
- class: pudding_box
  xyz: [0.0338, 0.3341, 0.0]
  rpy_deg: [0.0, 0.0, 66.62]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2706, 0.2859, 0.0]
  rpy_deg: [0.0, 0.0, -172.49]
  scale: 0.9
- class: cracker_box
  xyz: [0.2668, 0.1517, 0.0]
  rpy_deg: [0.0, 0.0, -137.17]
  scale: 1.1
- class: mug
  xyz: [0.0544, 0.1475, 0.0]
  rpy_deg: [0.0, 0.0, -62.95]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0522, 0.0864, 0.0]
  rpy_deg: [0.0, 0.0, 173.27]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2498, 0.146, 0.0]
  rpy_deg: [0.0, 0.0, -64.28]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1248, 0.1366, 0.0]
  rpy_deg: [0.0, 0.0, -173.74]
  scale: 1.1
- class: pudding_box
  xyz: [0.1065, 0.2372, 0.0]
  rpy_deg: [0.0, 0.0, 72.6]
  scale: 1.1
