format: msdm-scene/1
name: hard_7000003
objects:
- class: mug
  xyz: [-0.0041, 0.2781, 0.0]
  rpy_deg: [0.0, 0.0, -44.31]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1125, 0.2592, 0.0]
  rpy_deg: [0.0, 0.0, -158.55]
  scale: 1.1
- class: mug
  xyz: [0.3219, 0.3017, 0.0]
  rpy_deg: [0.0, 0.0, 133.84]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1258, 0.2498, 0.0]
  rpy_deg: [0.0, 0.0, -34.03]
  scale: 0.9
- class: wood_block
  xyz: [0.2851, 0.1137, 0.0]
  rpy_deg: [0.0, 0.0, 120.97]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2537, 0.0699, 0.0]
  rpy_deg: [0.0, 0.0, 28.96]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3249, 0.2434, 0.0]
  rpy_deg: [0.0, 0.0, -105.54]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3461, 0.3383, 0.0]
  rpy_deg: [0.0, 0.0, 68.68]
  scale: 0.9
- class: sugar_box
  xyz: [0.1969, 0.0624, 0.0]
  rpy_deg: [0.0, 0.0, 64.81]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0015, 0.1414, 0.0]
  rpy_deg: [0.0, 0.0, -162.41]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.207, 0.2448, 0.0]
  rpy_deg: [0.0, 0.0, 67.65]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1605, 0.0846, 0.0]
  rpy_deg: [0.0, 0.0, -148.37]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0625, 0.0565, 0.0]
  rpy_deg: [0.0, 0.0, -91.12]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3461, 0.082, 0.0]
  rpy_deg: [0.0, 0.0, -137.69]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0921, 0.3347, 0.0]
  rpy_deg: [0.0, 0.0, 101.89]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0245, 0.3568, 0.0]
  rpy_deg: [0.0, 0.0, -71.18]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2085, 0.3478, 0.0]
  rpy_deg: [0.0, 0.0, 162.22]
  scale: 1.1
- class: chips_can
  xyz: [0.1473, 0.1496, 0.0]
  rpy_deg: [0.0, 0.0, -64.82]
  scale: 1.1
- class: chips_can
  xyz: [-0.0801, 0.1061, 0.0]
  rpy_deg: [0.0, 0.0, 44.41]
  scale: 1.1
- class: sugar_box
  xyz: [-0.036, 0.0512, 0.0]
  rpy_deg: [0.0, 0.0, 150.82]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2136, 0.2416, 0.0]
  rpy_deg: [0.0, 0.0, 130.81]
  scale: 1.1
- class: mug
  xyz: [-0.2444, 0.328, 0.0]
  rpy_deg: [0.0, 0.0, 121.47]
  scale: 1.1
- class: chips_can
  xyz: [-0.2868, 0.1559, 0.0]
  rpy_deg: [0.0, 0.0, -129.34]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0633, 0.1475, 0.0]
  rpy_deg: [0.0, 0.0, -168.57]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1756, 0.3304, 0.0]
  rpy_deg: [0.0, 0.0, -3.07]
  scale: 0.9
