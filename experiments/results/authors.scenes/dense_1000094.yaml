format: msdm-scene/1
name: dense_1000094
objects:
- class: windex_bottle
  xyz: [-0.2104, 0.3102, 0.0]
  rpy_deg: [0.0, 0.0, 65.71]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2472, 0.3371, 0.0]
  rpy_deg: [0.0, 0.0, 131.35]
  scale: 1.0
- class: mug
  xyz: [-0.1809, 0.0993, 0.0]
  rpy_deg: [0.0, 0.0, -14.05]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1658, 0.2745, 0.0]
  rpy_deg: [0.0, 0.0, -3.9]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0524, 0.2471, 0.0]
  rpy_deg: [0.0, 0.0, 105.79]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1056, 0.335, 0.0]
  rpy_deg: [0.0, 0.0, -150.55]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2735, 0.2011, 0.0]
  rpy_deg: [0.0, 0.0, -56.36]
  scale: 1.1
- class: chips_can
  xyz: [0.3256, 0.2875, 0.0]
  rpy_deg: [0.0, 0.0, -63.69]
  scale: 1.0
- class: mug
  xyz: [0.0826, 0.0616, 0.0]
  rpy_deg: [0.0, 0.0, 17.1]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2932, 0.162, 0.0]
  rpy_deg: [0.0, 0.0, 150.63]
  scale: 1.1
- class: wood_block
  xyz: [0.3465, 0.0489, 0.0]
  rpy_deg: [0.0, 0.0, 94.17]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3613, 0.364, 0.0]
  rpy_deg: [0.0, 0.0, -16.44]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0626, 0.1913, 0.0]
  rpy_deg: [0.0, 0.0, 12.56]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0464, 0.1154, 0.0]
  rpy_deg: [0.0, 0.0, 97.04]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2477, 0.0809, 0.0]
  rpy_deg: [0.0, 0.0, -103.11]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2635, 0.0663, 0.0]
  rpy_deg: [0.0, 0.0, -7.41]
  scale: 1.0
- class: mug
  xyz: [-0.3278, 0.287, 0.0]
  rpy_deg: [0.0, 0.0, -95.33]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0045, 0.3466, 0.0]
  rpy_deg: [0.0, 0.0, -125.77]
  scale: 1.1
- class: sugar_box
  xyz: [0.1595, 0.1461, 0.0]
  rpy_deg: [0.0, 0.0, -168.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2183, 0.1593, 0.0]
  rpy_deg: [0.0, 0.0, 93.88]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3557, 0.0977, 0.0]
  rpy_deg: [0.0, 0.0, 171.59]
  scale: 1.0
