format: msdm-scene/1
name: dense_1000073
objects:
- class: chips_can
  xyz: [0.354, 0.1558, 0.0]
  rpy_deg: [0.0, 0.0, 173.35]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0454, 0.0971, 0.0]
  rpy_deg: [0.0, 0.0, -142.73]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.036, 0.2958, 0.0]
  rpy_deg: [0.0, 0.0, -153.04]
  scale: 0.9
- class: mug
  xyz: [0.1105, 0.2163, 0.0]
  rpy_deg: [0.0, 0.0, 142.93]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2753, 0.3186, 0.0]
  rpy_deg: [0.0, 0.0, -168.48]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2632, 0.1231, 0.0]
  rpy_deg: [0.0, 0.0, 93.37]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0541, 0.0799, 0.0]
  rpy_deg: [0.0, 0.0, 10.09]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2193, 0.0903, 0.0]
  rpy_deg: [0.0, 0.0, 140.04]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.308, 0.2802, 0.0]
  rpy_deg: [0.0, 0.0, 83.82]
  scale: 1.1
- class: chips_can
  xyz: [-0.1825, 0.3452, 0.0]
  rpy_deg: [0.0, 0.0, -77.4]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3462, 0.0426, 0.0]
  rpy_deg: [0.0, 0.0, -40.01]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1544, 0.2248, 0.0]
  rpy_deg: [0.0, 0.0, -31.12]
  scale: 0.9
- class: pudding_box
  xyz: [-0.04, 0.2067, 0.0]
  rpy_deg: [0.0, 0.0, 50.74]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2123, 0.2391, 0.0]
  rpy_deg: [0.0, 0.0, 49.5]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0955, 0.0585, 0.0]
  rpy_deg: [0.0, 0.0, -141.87]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0992, 0.3333, 0.0]
  rpy_deg: [0.0, 0.0, -76.72]
  scale: 1.0
- class: chips_can
  xyz: [-0.164, 0.1308, 0.0]
  rpy_deg: [0.0, 0.0, -179.67]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1312, 0.0712, 0.0]
  rpy_deg: [0.0, 0.0, -179.15]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2135, 0.2708, 0.0]
  rpy_deg: [0.0, 0.0, 74.36]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3084, 0.0231, 0.0]
  rpy_deg: [0.0, 0.0, -89.73]
  scale: 0.9
- class: chips_can
  xyz: [-0.3444, 0.2039, 0.0]
  rpy_deg: [0.0, 0.0, 108.78]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1083, 0.3233, 0.0]
  rpy_deg: [0.0, 0.0, -17.82]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3589, 0.3417, 0.0]
  rpy_deg: [0.0, 0.0, -7.74]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3417, 0.3479, 0.0]
  rpy_deg: [0.0, 0.0, -94.85]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3304, 0.0824, 0.0]
  rpy_deg: [0.0, 0.0, -109.15]
  scale: 1.0
