format: msdm-scene/1
name: dense_1000099
objects:
- class: master_chef_can
  xyz: [-0.321, 0.1231, 0.0]
  rpy_deg: [0.0, 0.0, -120.05]
  scale: 1.1
- class: pudding_box
  xyz: [0.205, 0.1059, 0.0]
  rpy_deg: [0.0, 0.0, -34.75]
  scale: 1.0
- class: wood_block
  xyz: [0.1245, 0.2136, 0.0]
  rpy_deg: [0.0, 0.0, -4.36]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0874, 0.1851, 0.0]
  rpy_deg: [0.0, 0.0, -160.83]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0858, 0.0753, 0.0]
  rpy_deg: [0.0, 0.0, -85.44]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.287, 0.0661, 0.0]
  rpy_deg: [0.0, 0.0, 73.3]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2278, 0.061, 0.0]
  rpy_deg: [0.0, 0.0, -143.41]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2069, 0.3531, 0.0]
  rpy_deg: [0.0, -0.01, -66.13]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2752, 0.3045, 0.0]
  rpy_deg: [0.0, 0.0, 31.99]
  scale: 1.0
- class: cracker_box
  xyz: [0.0003, 0.2242, 0.0]
  rpy_deg: [0.0, 0.0, 46.06]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2008, 0.2802, 0.0]
  rpy_deg: [0.01, 0.0, 42.82]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2981, 0.3338, 0.0]
  rpy_deg: [0.0, -0.01, 46.78]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2665, 0.2028, 0.0]
  rpy_deg: [0.0, 0.0, -54.12]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3591, 0.1416, 0.0]
  rpy_deg: [0.0, 0.0, 10.29]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3497, 0.3127, 0.0]
  rpy_deg: [0.0, 0.0, -141.38]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2472, 0.2085, 0.0]
  rpy_deg: [0.0, 0.0, -136.3]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1517, 0.2805, 0.0]
  rpy_deg: [0.0, 0.0, -114.69]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0697, 0.0782, 0.0]
  rpy_deg: [0.0, 0.0, -26.0]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1154, 0.3254, 0.0]
  rpy_deg: [0.0, 0.0, -121.11]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0377, 0.3478, 0.0]
  rpy_deg: [0.0, 0.0, 46.05]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0827, 0.3283, 0.0]
  rpy_deg: [0.0, 0.0, 48.42]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.346, 0.2703, 0.0]
  rpy_deg: [0.0, 0.0, 179.43]
  scale: 0.9
- class: gelatin_box
  xyz: [0.207, 0.3521, 0.0]
  rpy_deg: [0.01, 0.0, -151.1]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1373, 0.1435, 0.0]
  rpy_deg: [0.0, 0.0, -102.94]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2232, 0.2858, 0.0]
  rpy_deg: [0.0, 0.0, 8.44]
  scale: 0.9
