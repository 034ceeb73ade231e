format: msdm-scene/1
name: random_1000035
objects:
- class: bleach_cleanser
  xyz: [-0.0232, 0.3342, 0.0]
  rpy_deg: [0.0, 0.0, 108.59]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3095, 0.1805, 0.0]
  rpy_deg: [0.0, 0.0, -28.81]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1455, 0.1582, 0.0]
  rpy_deg: [0.0, 0.0, -178.02]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1782, 0.1183, 0.0]
  rpy_deg: [0.0, 0.0, -136.79]
  scale: 1.1
- class: sugar_box
  xyz: [0.1198, 0.3225, 0.0]
  rpy_deg: [0.0, 0.0, -93.07]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3405, 0.2014, 0.0]
  rpy_deg: [0.0, 0.0, -28.58]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0198, 0.1136, 0.0]
  rpy_deg: [0.0, 0.0, -178.66]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2979, 0.2885, 0.0]
  rpy_deg: [0.0, 0.0, 158.23]
  scale: 1.1
- class: pudding_box
  xyz: [0.0562, 0.1827, 0.0]
  rpy_deg: [0.0, 0.0, -106.82]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1779, 0.3234, 0.0]
  rpy_deg: [0.0, 0.0, 53.24]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1425, 0.0648, 0.0]
  rpy_deg: [0.0, 0.0, -72.23]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0559, 0.0908, 0.0]
  rpy_deg: [0.0, 0.0, 129.85]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2016, 0.2239, 0.0]
  rpy_deg: [0.0, 0.0, -98.21]
  scale: 1.1
- class: sugar_box
  xyz: [0.3431, 0.2816, 0.0]
  rpy_deg: [0.0, 0.0, 124.31]
  scale: 0.9
