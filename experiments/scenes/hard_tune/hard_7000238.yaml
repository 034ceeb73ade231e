format: msdm-scene/1
name: hard_7000238
objects:
- class: gelatin_box
  xyz: [0.1538, 0.3273, 0.0]
  rpy_deg: [0.0, 0.0, -28.18]
  scale: 0.9
- class: cracker_box
  xyz: [0.1182, 0.0815, 0.0]
  rpy_deg: [0.0, 0.0, 126.17]
  scale: 1.0
- class: pudding_box
  xyz: [0.2198, 0.281, 0.0]
  rpy_deg: [0.0, 0.0, 47.82]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3317, 0.2796, 0.0]
  rpy_deg: [0.0, 0.0, 28.25]
  scale: 1.0
- class: wood_block
  xyz: [0.302, 0.1189, 0.0]
  rpy_deg: [0.0, 0.0, 103.46]
  scale: 0.9
- class: mug
  xyz: [-0.3189, 0.294, 0.0]
  rpy_deg: [0.0, 0.0, 117.39]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1045, 0.2932, 0.0]
  rpy_deg: [0.0, 0.0, 29.1]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0295, 0.2997, 0.0]
  rpy_deg: [0.0, 0.0, 3.64]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0619, 0.1011, 0.0]
  rpy_deg: [0.0, 0.0, -157.67]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2155, 0.076, 0.0]
  rpy_deg: [0.0, 0.01, -62.36]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.295, 0.1335, 0.0]
  rpy_deg: [0.0, 0.0, 72.32]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1964, 0.3319, 0.0]
  rpy_deg: [0.0, 0.0, 117.5]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1671, 0.2411, 0.0]
  rpy_deg: [0.0, 0.0, -121.45]
  scale: 1.1
- class: sugar_box
  xyz: [0.1131, 0.1469, 0.0]
  rpy_deg: [0.0, 0.0, -54.75]
  scale: 1.0
- class: sugar_box
  xyz: [0.2041, 0.0483, 0.0]
  rpy_deg: [0.0, 0.0, 117.25]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1913, 0.1542, 0.0]
  rpy_deg: [0.0, 0.0, -73.81]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1927, 0.2455, 0.0]
  rpy_deg: [0.0, 0.0, -79.27]
  scale: 0.9
- class: mug
  xyz: [0.2457, 0.3558, 0.0]
  rpy_deg: [0.0, 0.0, -30.1]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0167, 0.1157, 0.0]
  rpy_deg: [0.0, 0.0, 20.59]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3315, 0.0584, 0.0]
  rpy_deg: [0.0, 0.0, 78.91]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3502, 0.2368, 0.0]
  rpy_deg: [0.0, 0.0, -105.09]
  scale: 1.0
- class: sugar_box
  xyz: [-0.135, 0.0497, 0.0]
  rpy_deg: [0.0, 0.0, -63.41]
  scale: 1.0
- class: sugar_box
  xyz: [0.3025, 0.0227, 0.0]
  rpy_deg: [0.0, 0.0, 89.89]
  scale: 0.9
