format: msdm-scene/1
name: hard_6000059
objects:
- class: master_chef_can
  xyz: [0.2218, 0.3478, 0.0]
  rpy_deg: [0.0, 0.0, 39.9]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2661, 0.0831, 0.0]
  rpy_deg: [0.0, 0.0, -122.11]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1374, 0.2813, 0.0]
  rpy_deg: [0.0, 0.0, -50.92]
  scale: 1.1
- class: cracker_box
  xyz: [0.3024, 0.114, 0.0]
  rpy_deg: [0.0, 0.0, 135.64]
  scale: 1.1
- class: wood_block
  xyz: [-0.1326, 0.0848, 0.0]
  rpy_deg: [0.0, 0.0, -16.5]
  scale: 1.0
- class: cracker_box
  xyz: [0.0728, 0.1055, 0.0]
  rpy_deg: [0.0, 0.0, -168.34]
  scale: 1.0
- class: pudding_box
  xyz: [0.2731, 0.2793, 0.0]
  rpy_deg: [0.0, 0.0, -42.63]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0485, 0.2897, 0.0]
  rpy_deg: [0.0, 0.0, -19.33]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1117, 0.2377, 0.0]
  rpy_deg: [0.0, 0.0, 52.8]
  scale: 1.1
- class: wood_block
  xyz: [0.1647, 0.1516, 0.0]
  rpy_deg: [0.0, 0.0, -175.93]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0038, 0.0712, 0.0]
  rpy_deg: [0.0, 0.0, 34.41]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2271, 0.3156, 0.0]
  rpy_deg: [0.0, 0.0, 94.79]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.0351, 0.1541, 0.0]
  rpy_deg: [0.0, 0.0, 106.36]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3558, 0.2684, 0.0]
  rpy_deg: [0.0, 0.0, -35.6]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0456, 0.2465, 0.0]
  rpy_deg: [0.0, 0.0, -5.46]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3288, 0.1586, 0.0]
  rpy_deg: [0.0, 0.0, -72.18]
  scale: 1.1
- class: pudding_box
  xyz: [0.3449, 0.2842, 0.0]
  rpy_deg: [0.0, 0.0, 168.23]
  scale: 1.0
- class: chips_can
  xyz: [0.1744, 0.0489, 0.0]
  rpy_deg: [0.0, 0.0, 166.33]
  scale: 1.1
- class: chips_can
  xyz: [-0.2077, 0.1442, 0.0]
  rpy_deg: [0.0, 0.0, -168.33]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0415, 0.3366, 0.0]
  rpy_deg: [0.0, 0.0, 1.66]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3165, 0.3394, 0.0]
  rpy_deg: [0.01, 0.0, -14.77]
  scale: 0.9
- class: pudding_box
  xyz: [0.1427, 0.2944, 0.0]
  rpy_deg: [0.0, 0.0, 76.2]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3529, 0.0504, 0.0]
  rpy_deg: [0.0, 0.0, -145.08]
  scale: 0.9
