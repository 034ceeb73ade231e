format: msdm-scene/1
name: hard_7000005
objects:
- class: cracker_box
  xyz: [0.0873, 0.1164, 0.0]
  rpy_deg: [0.0, 0.0, -6.53]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2818, 0.0773, 0.0]
  rpy_deg: [0.0, 0.0, -2.64]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1913, 0.3323, 0.0]
  rpy_deg: [0.0, 0.0, -157.26]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0711, 0.0869, 0.0]
  rpy_deg: [0.0, 0.0, 30.19]
  scale: 1.0
- class: mug
  xyz: [0.0232, 0.2563, 0.0]
  rpy_deg: [0.0, 0.0, -163.36]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2177, 0.0719, 0.0]
  rpy_deg: [0.0, 0.0, 78.41]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1827, 0.3228, 0.0]
  rpy_deg: [0.0, 0.0, 66.74]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3259, 0.1462, 0.0]
  rpy_deg: [0.0, 0.0, -77.83]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2297, 0.2485, 0.0]
  rpy_deg: [0.0, 0.0, -156.09]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.1929, 0.0714, 0.0]
  rpy_deg: [0.0, 0.0, -83.62]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3489, 0.2547, 0.0]
  rpy_deg: [0.0, 0.0, 145.2]
  scale: 1.1
- class: chips_can
  xyz: [0.0089, 0.125, 0.0]
  rpy_deg: [0.0, 0.0, 109.24]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0485, 0.3155, 0.0]
  rpy_deg: [0.0, 0.0, -44.83]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1108, 0.2923, 0.0]
  rpy_deg: [0.0, 0.0, 6.82]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2834, 0.2332, 0.0]
  rpy_deg: [0.0, 0.0, 4.11]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3116, 0.312, 0.0]
  rpy_deg: [0.0, 0.0, 84.73]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1729, 0.159, 0.0]
  rpy_deg: [0.0, 0.0, -110.58]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2177, 0.1661, 0.0]
  rpy_deg: [0.0, 0.0, -80.17]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1076, 0.2498, 0.0]
  rpy_deg: [0.0, 0.0, -171.9]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3258, 0.3441, 0.0]
  rpy_deg: [0.0, 0.0, -122.92]
  scale: 1.1
- class: chips_can
  xyz: [0.3316, 0.072, 0.0]
  rpy_deg: [0.0, 0.0, -78.14]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3562, 0.2457, 0.0]
  rpy_deg: [0.0, 0.0, 142.06]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1138, 0.3497, 0.0]
  rpy_deg: [0.0, 0.0, 69.46]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0451, 0.3396, 0.0]
  rpy_deg: [0.0, 0.0, -159.81]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1905, 0.2503, 0.0]
  rpy_deg: [0.0, 0.0, 60.64]
  scale: 0.9
