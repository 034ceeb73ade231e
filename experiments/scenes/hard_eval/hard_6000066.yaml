format: msdm-scene/1
name: hard_6000066
objects:
- class: cracker_box
  xyz: [-0.2948, 0.1172, 0.0]
  rpy_deg: [0.0, 0.0, -165.37]
  scale: 0.9
- class: gelatin_box
  xyz: [0.28, 0.2397, 0.0]
  rpy_deg: [0.0, 0.0, -52.14]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2318, 0.1147, 0.0]
  rpy_deg: [0.0, 0.0, -39.82]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0178, 0.1015, 0.0]
  rpy_deg: [0.0, 0.0, -113.54]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1711, 0.1416, 0.0]
  rpy_deg: [0.0, 0.0, -115.28]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1345, 0.25, 0.0]
  rpy_deg: [0.0, 0.0, -10.93]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1078, 0.1397, 0.0]
  rpy_deg: [0.0, -0.01, 65.3]
  scale: 0.9
- class: mug
  xyz: [0.1418, 0.3209, 0.0]
  rpy_deg: [0.0, 0.0, -128.77]
  scale: 1.1
- class: chips_can
  xyz: [0.0952, 0.0616, 0.0]
  rpy_deg: [0.0, 0.0, 109.26]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3152, 0.0775, 0.0]
  rpy_deg: [0.0, 0.0, 134.38]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3197, 0.3289, 0.0]
  rpy_deg: [0.0, 0.0, 41.19]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3436, 0.2976, 0.0]
  rpy_deg: [0.0, 0.0, -126.81]
  scale: 1.1
- class: chips_can
  xyz: [-0.1147, 0.0483, 0.0]
  rpy_deg: [0.0, 0.0, -40.41]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2357, 0.301, 0.0]
  rpy_deg: [0.0, 0.0, -17.72]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0294, 0.303, 0.0]
  rpy_deg: [0.0, 0.0, -139.66]
  scale: 0.9
- class: mug
  xyz: [0.2507, 0.3375, 0.0]
  rpy_deg: [0.0, 0.0, 153.72]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1299, 0.3403, 0.0]
  rpy_deg: [0.0, 0.0, 131.5]
  scale: 0.9
- class: mug
  xyz: [0.2068, 0.2515, 0.0]
  rpy_deg: [0.0, 0.0, 164.9]
  scale: 0.9
- class: pudding_box
  xyz: [0.0448, 0.229, 0.0]
  rpy_deg: [0.0, 0.0, 85.9]
  scale: 1.0
- class: chips_can
  xyz: [-0.3559, 0.041, 0.0]
  rpy_deg: [0.0, 0.0, 47.19]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1912, 0.2709, 0.0]
  rpy_deg: [0.0, 0.0, -11.08]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3514, 0.1278, 0.0]
  rpy_deg: [0.0, 0.0, -167.33]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0439, 0.3638, 0.0]
  rpy_deg: [0.0, 0.0, -97.18]
  scale: 0.9
