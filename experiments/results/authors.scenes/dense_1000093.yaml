format: msdm-scene/1
name: dense_1000093
objects:
- class: chips_can
  xyz: [0.0676, 0.098, 0.0]
  rpy_deg: [0.0, 0.0, -150.67]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0116, 0.2933, 0.0]
  rpy_deg: [0.0, 0.0, 170.57]
  scale: 0.9
- class: mug
  xyz: [0.2226, 0.1663, 0.0]
  rpy_deg: [0.0, 0.0, 29.12]
  scale: 1.0
- class: wood_block
  xyz: [0.1343, 0.2599, 0.0]
  rpy_deg: [0.0, 0.0, 132.21]
  scale: 1.1
- class: mug
  xyz: [-0.2617, 0.3004, 0.0]
  rpy_deg: [0.0, 0.0, 150.63]
  scale: 1.0
- class: mug
  xyz: [-0.3589, 0.303, 0.0]
  rpy_deg: [0.0, 0.0, -92.75]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2616, 0.3392, 0.0]
  rpy_deg: [0.0, 0.0, -119.3]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0535, 0.1751, 0.0]
  rpy_deg: [0.0, 0.0, 22.39]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2607, 0.163, 0.0]
  rpy_deg: [0.0, 0.0, 83.3]
  scale: 1.1
- class: mug
  xyz: [0.3032, 0.0603, 0.0]
  rpy_deg: [0.0, 0.0, 74.69]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2815, 0.088, 0.0]
  rpy_deg: [0.0, -0.01, -90.28]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1301, 0.1319, 0.0]
  rpy_deg: [0.0, 0.0, 125.58]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3148, 0.2288, 0.0]
  rpy_deg: [0.0, 0.0, -159.68]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0038, 0.0329, 0.0]
  rpy_deg: [0.0, 0.0, -95.65]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1613, 0.319, 0.0]
  rpy_deg: [0.0, 0.0, 39.79]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1947, 0.0723, 0.0]
  rpy_deg: [0.0, 0.0, 111.69]
  scale: 1.1
- class: mug
  xyz: [0.1639, 0.0572, 0.0]
  rpy_deg: [0.0, 0.0, 23.63]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0956, 0.047, 0.0]
  rpy_deg: [0.0, 0.0, 85.16]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1223, 0.3613, 0.0]
  rpy_deg: [0.0, 0.0, 87.2]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2845, 0.035, 0.0]
  rpy_deg: [0.0, 0.0, -76.85]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.048, 0.1908, 0.0]
  rpy_deg: [0.0, 0.0, 3.09]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1437, 0.1515, 0.0]
  rpy_deg: [0.0, 0.0, 88.03]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.365, 0.3356, 0.0]
  rpy_deg: [0.0, 0.0, -65.72]
  scale: 0.9
