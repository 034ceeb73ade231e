format: msdm-scene/1
name: dense_1000042
objects:
- class: mustard_bottle
  xyz: [0.1735, 0.3112, 0.0]
  rpy_deg: [0.0, 0.0, -98.15]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3236, 0.3447, 0.0]
  rpy_deg: [0.0, 0.0, -68.53]
  scale: 1.0
- class: chips_can
  xyz: [-0.132, 0.2928, 0.0]
  rpy_deg: [0.0, 0.0, 150.71]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2517, 0.3168, 0.0]
  rpy_deg: [0.0, 0.0, 147.64]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0061, 0.2151, 0.0]
  rpy_deg: [0.0, 0.0, -123.15]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0525, 0.3157, 0.0]
  rpy_deg: [0.0, 0.0, 157.91]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1637, 0.2107, 0.0]
  rpy_deg: [0.0, 0.0, 90.3]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2747, 0.0533, 0.0]
  rpy_deg: [0.0, 0.01, -53.21]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0246, 0.0974, 0.0]
  rpy_deg: [0.0, 0.0, -137.59]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1021, 0.1435, 0.0]
  rpy_deg: [0.0, -0.01, 122.81]
  scale: 1.1
- class: cracker_box
  xyz: [0.1426, 0.1538, 0.0]
  rpy_deg: [0.0, 0.0, 174.85]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3129, 0.108, 0.0]
  rpy_deg: [0.0, 0.0, -160.06]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3398, 0.0829, 0.0]
  rpy_deg: [0.0, 0.0, 159.53]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3152, 0.2179, 0.0]
  rpy_deg: [0.0, 0.0, 49.8]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3084, 0.2224, 0.0]
  rpy_deg: [0.0, 0.0, -0.3]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1028, 0.0643, 0.0]
  rpy_deg: [0.0, 0.0, -35.71]
  scale: 1.0
- class: chips_can
  xyz: [0.234, 0.1778, 0.0]
  rpy_deg: [0.0, 0.0, -141.83]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1882, 0.1299, 0.0]
  rpy_deg: [0.0, 0.01, 137.45]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0609, 0.0783, 0.0]
  rpy_deg: [0.0, 0.0, -23.91]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0191, 0.3413, 0.0]
  rpy_deg: [0.0, 0.0, 161.96]
  scale: 0.9
- class: chips_can
  xyz: [0.0916, 0.2687, 0.0]
  rpy_deg: [0.0, 0.0, 125.95]
  scale: 0.9
- class: sugar_box
  xyz: [0.0879, 0.374, 0.0]
  rpy_deg: [0.0, 0.0, -88.83]
  scale: 0.9
- class: sugar_box
  xyz: [0.2539, 0.0457, 0.0]
  rpy_deg: [0.0, 0.0, -115.86]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3679, 0.2943, 0.0]
  rpy_deg: [0.0, 0.0, -173.24]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1305, 0.0313, 0.0]
  rpy_deg: [0.0, 0.0, -86.66]
  scale: 0.9
