format: msdm-scene/1
name: hard_6000046
objects:
- class: gelatin_box
  xyz: [0.101, 0.2494, 0.0]
  rpy_deg: [-0.01, 0.01, -97.65]
  scale: 0.9
- class: wood_block
  xyz: [0.3176, 0.1092, 0.0]
  rpy_deg: [0.0, 0.0, 119.13]
  scale: 0.9
- class: gelatin_box
  xyz: [0.286, 0.3156, 0.0]
  rpy_deg: [0.0, -0.01, 161.9]
  scale: 1.0
- class: wood_block
  xyz: [0.1523, 0.083, 0.0]
  rpy_deg: [0.0, 0.0, 20.29]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1768, 0.0903, 0.0]
  rpy_deg: [0.0, 0.0, 131.84]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1132, 0.3295, 0.0]
  rpy_deg: [0.0, 0.0, -43.54]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2125, 0.2639, 0.0]
  rpy_deg: [0.0, 0.0, 179.19]
  scale: 0.9
- class: cracker_box
  xyz: [0.0133, 0.1204, 0.0]
  rpy_deg: [0.0, 0.0, 115.71]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0585, 0.2903, 0.0]
  rpy_deg: [0.0, 0.0, 137.94]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3246, 0.0728, 0.0]
  rpy_deg: [0.0, 0.0, -121.12]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3195, 0.2972, 0.0]
  rpy_deg: [0.0, 0.0, 144.37]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1499, 0.3247, 0.0]
  rpy_deg: [0.0, 0.0, 115.83]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0228, 0.2581, 0.0]
  rpy_deg: [0.0, 0.0, -31.88]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2155, 0.2373, 0.0]
  rpy_deg: [0.0, 0.0, 10.39]
  scale: 1.1
- class: sugar_box
  xyz: [0.2313, 0.1164, 0.0]
  rpy_deg: [0.0, 0.0, -160.5]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2579, 0.1569, 0.0]
  rpy_deg: [0.0, 0.0, -143.22]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0343, 0.0345, 0.0]
  rpy_deg: [0.0, 0.0, 94.22]
  scale: 1.0
- class: mug
  xyz: [0.3448, 0.2783, 0.0]
  rpy_deg: [0.0, 0.0, 104.83]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2396, 0.3343, 0.0]
  rpy_deg: [0.0, 0.0, -23.14]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0558, 0.164, 0.0]
  rpy_deg: [0.0, -0.01, 104.47]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3019, 0.3521, 0.0]
  rpy_deg: [0.0, 0.01, -115.38]
  scale: 0.9
- class: mug
  xyz: [0.0266, 0.346, 0.0]
  rpy_deg: [0.0, 0.0, -178.54]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1826, 0.354, 0.0]
  rpy_deg: [0.0, 0.0, 160.09]
  scale: 1.0
- class: chips_can
  xyz: [0.0659, 0.0598, 0.0]
  rpy_deg: [0.0, 0.0, -105.31]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1268, 0.0559, 0.0]
  rpy_deg: [0.0, 0.0, 133.65]
  scale: 1.0
