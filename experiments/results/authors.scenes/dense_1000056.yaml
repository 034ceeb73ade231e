format: msdm-scene/1
name: dense_1000056
objects:
- class: mug
  xyz: [-0.202, 0.2379, 0.0]
  rpy_deg: [0.0, 0.0, -177.56]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1711, 0.1789, 0.0]
  rpy_deg: [0.0, 0.0, 122.75]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0034, 0.1108, 0.0]
  rpy_deg: [0.0, 0.0, 14.07]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2498, 0.1725, 0.0]
  rpy_deg: [0.0, 0.0, 5.31]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2253, 0.3209, 0.0]
  rpy_deg: [0.0, 0.0, -74.43]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2543, 0.0928, 0.0]
  rpy_deg: [0.0, 0.0, 153.39]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1195, 0.0755, 0.0]
  rpy_deg: [0.0, 0.0, -87.91]
  scale: 1.0
- class: cracker_box
  xyz: [0.018, 0.3027, 0.0]
  rpy_deg: [0.0, 0.0, 66.71]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1861, 0.0504, 0.0]
  rpy_deg: [0.0, 0.0, 74.21]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1306, 0.2396, 0.0]
  rpy_deg: [0.0, 0.0, 153.2]
  scale: 1.0
- class: chips_can
  xyz: [-0.3106, 0.3267, 0.0]
  rpy_deg: [0.0, 0.0, -160.01]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0459, 0.2132, 0.0]
  rpy_deg: [0.0, 0.0, 103.3]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2504, 0.2832, 0.0]
  rpy_deg: [0.0, 0.0, -57.43]
  scale: 1.1
- class: cracker_box
  xyz: [0.2997, 0.2049, 0.0]
  rpy_deg: [0.0, 0.0, -112.96]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3386, 0.0824, 0.0]
  rpy_deg: [0.0, 0.0, 134.02]
  scale: 1.0
- class: chips_can
  xyz: [-0.3517, 0.1834, 0.0]
  rpy_deg: [0.0, 0.0, 169.14]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0797, 0.1118, 0.0]
  rpy_deg: [0.0, 0.0, 29.37]
  scale: 1.1
- class: mug
  xyz: [0.0547, 0.1775, 0.0]
  rpy_deg: [0.0, 0.0, 85.62]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3489, 0.3567, 0.0]
  rpy_deg: [0.0, 0.0, -98.11]
  scale: 1.1
- class: chips_can
  xyz: [0.3174, 0.0462, 0.0]
  rpy_deg: [0.0, 0.0, -103.21]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1474, 0.1078, 0.0]
  rpy_deg: [0.0, 0.0, 79.47]
  scale: 0.9
- class: chips_can
  xyz: [-0.16, 0.3592, 0.0]
  rpy_deg: [0.0, 0.0, -171.99]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3279, 0.277, 0.0]
  rpy_deg: [0.0, 0.0, 25.19]
  scale: 1.0
- class: chips_can
  xyz: [-0.3569, 0.2641, 0.0]
  rpy_deg: [0.0, 0.0, -8.08]
  scale: 0.9
- class: chips_can
  xyz: [0.1346, 0.3506, 0.0]
  rpy_deg: [0.0, 0.0, 128.78]
  scale: 1.1
