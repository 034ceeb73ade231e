format: msdm-scene/1
name: hard_7000063
objects:
- class: wood_block
  xyz: [-0.1129, 0.1049, 0.0]
  rpy_deg: [0.0, 0.0, -98.27]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2654, 0.0698, 0.0]
  rpy_deg: [0.0, 0.0, -19.08]
  scale: 1.1
- class: pudding_box
  xyz: [0.2441, 0.3509, 0.0]
  rpy_deg: [0.0, -0.01, -57.88]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1515, 0.0866, 0.0]
  rpy_deg: [0.0, 0.0, 166.65]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3204, 0.1356, 0.0]
  rpy_deg: [0.0, 0.0, -126.64]
  scale: 1.0
- class: cracker_box
  xyz: [0.0235, 0.0795, 0.0]
  rpy_deg: [0.0, 0.0, -141.74]
  scale: 0.9
- class: mug
  xyz: [-0.311, 0.267, 0.0]
  rpy_deg: [0.0, 0.0, 59.35]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0609, 0.2936, 0.0]
  rpy_deg: [0.0, 0.0, -111.12]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2088, 0.1441, 0.0]
  rpy_deg: [0.0, 0.0, 178.34]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2154, 0.3071, 0.0]
  rpy_deg: [0.0, 0.0, 158.97]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1501, 0.3231, 0.0]
  rpy_deg: [0.01, 0.0, -150.61]
  scale: 0.9
- class: sugar_box
  xyz: [0.3682, 0.0836, 0.0]
  rpy_deg: [0.0, 0.0, -170.44]
  scale: 0.9
- class: pudding_box
  xyz: [0.1258, 0.2663, 0.0]
  rpy_deg: [0.0, 0.0, 67.17]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3387, 0.2563, 0.0]
  rpy_deg: [0.0, 0.0, -156.99]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0556, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, -35.35]
  scale: 1.1
- class: sugar_box
  xyz: [0.2357, 0.167, 0.0]
  rpy_deg: [0.0, 0.0, -76.93]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0034, 0.3243, 0.0]
  rpy_deg: [0.0, 0.0, -174.63]
  scale: 1.0
- class: pudding_box
  xyz: [0.2833, 0.3097, 0.0]
  rpy_deg: [0.0, 0.0, -57.81]
  scale: 1.1
- class: mug
  xyz: [-0.138, 0.2398, 0.0]
  rpy_deg: [0.0, 0.0, 120.6]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3325, 0.0581, 0.0]
  rpy_deg: [0.0, 0.0, 56.64]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1475, 0.3569, 0.0]
  rpy_deg: [0.0, 0.0, -172.8]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.003, 0.2359, 0.0]
  rpy_deg: [0.0, 0.0, 118.44]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2085, 0.0467, 0.0]
  rpy_deg: [0.0, 0.0, -67.72]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2654, 0.3511, 0.0]
  rpy_deg: [0.0, 0.0, -61.11]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3626, 0.3368, 0.0]
  rpy_deg: [0.0, 0.0, 51.64]
  scale: 0.9
