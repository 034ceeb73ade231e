format: msdm-scene/1
name: dense_1000048
objects:
- class: bleach_cleanser
  xyz: [-0.0014, 0.0523, 0.0]
  rpy_deg: [0.0, 0.0, 111.13]
  scale: 0.9
- class: sugar_box
  xyz: [0.2813, 0.2334, 0.0]
  rpy_deg: [0.0, 0.0, -161.36]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2699, 0.1584, 0.0]
  rpy_deg: [0.0, 0.0, -112.57]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1725, 0.2527, 0.0]
  rpy_deg: [0.0, 0.0, 67.71]
  scale: 0.9
- class: mug
  xyz: [-0.1515, 0.2864, 0.0]
  rpy_deg: [0.0, 0.0, 33.83]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2018, 0.1054, 0.0]
  rpy_deg: [0.0, 0.0, 91.85]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3187, 0.2264, 0.0]
  rpy_deg: [0.0, 0.0, -40.1]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3018, 0.0611, 0.0]
  rpy_deg: [0.0, 0.0, -144.08]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2927, 0.1225, 0.0]
  rpy_deg: [0.0, 0.0, -75.65]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0747, 0.1487, 0.0]
  rpy_deg: [0.0, 0.0, -23.46]
  scale: 1.1
- class: wood_block
  xyz: [-0.0263, 0.1679, 0.0]
  rpy_deg: [0.0, 0.0, 70.15]
  scale: 1.1
- class: wood_block
  xyz: [0.0113, 0.3021, 0.0]
  rpy_deg: [0.0, 0.0, 78.79]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1319, 0.3469, 0.0]
  rpy_deg: [0.0, 0.0, -55.57]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2804, 0.3295, 0.0]
  rpy_deg: [0.0, 0.0, 88.95]
  scale: 1.1
- class: chips_can
  xyz: [-0.1532, 0.1237, 0.0]
  rpy_deg: [0.0, 0.0, -44.76]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.356, 0.2305, 0.0]
  rpy_deg: [0.0, 0.0, 66.92]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2648, 0.327, 0.0]
  rpy_deg: [0.0, 0.0, 76.13]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2959, 0.0628, 0.0]
  rpy_deg: [0.0, 0.0, 94.47]
  scale: 1.0
- class: chips_can
  xyz: [-0.2172, 0.2185, 0.0]
  rpy_deg: [0.0, 0.0, 126.39]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2055, 0.0499, 0.0]
  rpy_deg: [0.0, 0.0, 169.46]
  scale: 1.0
- class: chips_can
  xyz: [0.1021, 0.0534, 0.0]
  rpy_deg: [0.0, 0.0, 86.13]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1339, 0.0419, 0.0]
  rpy_deg: [0.0, 0.0, 127.03]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3609, 0.3295, 0.0]
  rpy_deg: [0.0, 0.0, -20.53]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0774, 0.0545, 0.0]
  rpy_deg: [0.0, 0.0, 173.21]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1242, 0.1913, 0.0]
  rpy_deg: [-0.01, 0.0, 26.37]
  scale: 1.1
