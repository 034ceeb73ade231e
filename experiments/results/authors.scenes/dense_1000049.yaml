format: msdm-scene/1
name: dense_1000049
objects:
- class: sugar_box
  xyz: [-0.326, 0.2353, 0.0]
  rpy_deg: [0.0, 0.0, -39.36]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0667, 0.0878, 0.0]
  rpy_deg: [0.0, 0.0, -169.69]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.127, 0.1946, 0.0]
  rpy_deg: [0.0, 0.0, 148.98]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0779, 0.2477, 0.0]
  rpy_deg: [0.0, 0.0, 42.65]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2251, 0.2636, 0.0]
  rpy_deg: [0.0, 0.0, -17.15]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1793, 0.3368, 0.0]
  rpy_deg: [0.0, 0.0, 17.6]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3276, 0.2965, 0.0]
  rpy_deg: [0.0, 0.0, -145.85]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1957, 0.1191, 0.0]
  rpy_deg: [0.0, 0.0, 157.13]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.27, 0.1006, 0.0]
  rpy_deg: [0.0, 0.0, 27.51]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1369, 0.3218, 0.0]
  rpy_deg: [0.0, 0.0, -99.36]
  scale: 0.9
- class: cracker_box
  xyz: [0.0683, 0.162, 0.0]
  rpy_deg: [0.0, 0.0, 92.24]
  scale: 0.9
- class: chips_can
  xyz: [0.0196, 0.3083, 0.0]
  rpy_deg: [0.0, 0.0, -31.03]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2818, 0.183, 0.0]
  rpy_deg: [0.0, 0.0, 16.77]
  scale: 1.1
- class: chips_can
  xyz: [0.282, 0.0803, 0.0]
  rpy_deg: [0.0, 0.0, 49.0]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1911, 0.1215, 0.0]
  rpy_deg: [0.0, 0.0, -163.47]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.187, 0.2284, 0.0]
  rpy_deg: [0.0, 0.0, -166.65]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0485, 0.0758, 0.0]
  rpy_deg: [0.0, 0.0, -108.74]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3437, 0.3339, 0.0]
  rpy_deg: [0.0, 0.0, 11.22]
  scale: 1.1
- class: mug
  xyz: [0.2322, 0.3506, 0.0]
  rpy_deg: [0.0, 0.0, -72.48]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2568, 0.1937, 0.0]
  rpy_deg: [0.0, 0.0, -89.82]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0964, 0.3023, 0.0]
  rpy_deg: [0.0, 0.0, 155.38]
  scale: 0.9
- class: gelatin_box
  xyz: [0.184, 0.0369, 0.0]
  rpy_deg: [0.0, 0.0, 107.6]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3473, 0.1248, 0.0]
  rpy_deg: [0.0, 0.0, -32.57]
  scale: 1.1
