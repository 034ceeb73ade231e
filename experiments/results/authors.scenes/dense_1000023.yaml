format: msdm-scene/1
name: dense_1000023
objects:
- class: bleach_cleanser
  xyz: [-0.2436, 0.141, 0.0]
  rpy_deg: [0.0, 0.0, 76.12]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2971, 0.0524, 0.0]
  rpy_deg: [0.0, 0.0, -70.44]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1355, 0.1059, 0.0]
  rpy_deg: [0.0, 0.0, 8.93]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1528, 0.3063, 0.0]
  rpy_deg: [0.0, 0.0, -179.72]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0188, 0.1409, 0.0]
  rpy_deg: [0.0, 0.0, 173.85]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0104, 0.2511, 0.0]
  rpy_deg: [0.0, 0.0, -26.77]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3447, 0.205, 0.0]
  rpy_deg: [0.0, 0.0, -175.86]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3513, 0.1304, 0.0]
  rpy_deg: [0.0, 0.0, -166.15]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2437, 0.3162, 0.0]
  rpy_deg: [0.0, 0.0, -46.53]
  scale: 0.9
- class: cracker_box
  xyz: [0.1762, 0.324, 0.0]
  rpy_deg: [0.0, 0.0, -104.14]
  scale: 1.1
- class: pudding_box
  xyz: [0.1836, 0.2219, 0.0]
  rpy_deg: [0.0, 0.0, -128.88]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3181, 0.2295, 0.0]
  rpy_deg: [0.0, 0.0, -114.83]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1463, 0.0536, 0.0]
  rpy_deg: [0.0, 0.0, 106.81]
  scale: 1.1
- class: wood_block
  xyz: [0.2469, 0.1235, 0.0]
  rpy_deg: [0.0, 0.0, -109.9]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0743, 0.1906, 0.0]
  rpy_deg: [0.01, 0.0, 119.06]
  scale: 0.9
- class: chips_can
  xyz: [0.3486, 0.3289, 0.0]
  rpy_deg: [0.0, 0.0, -130.05]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0629, 0.3392, 0.0]
  rpy_deg: [0.0, 0.0, 18.65]
  scale: 1.0
- class: sugar_box
  xyz: [0.0288, 0.0525, 0.0]
  rpy_deg: [0.0, 0.0, -57.91]
  scale: 0.9
- class: mug
  xyz: [-0.3092, 0.0565, 0.0]
  rpy_deg: [0.0, 0.0, -125.72]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1426, 0.1694, 0.0]
  rpy_deg: [0.0, 0.0, 110.25]
  scale: 1.1
- class: chips_can
  xyz: [-0.2178, 0.224, 0.0]
  rpy_deg: [0.0, 0.0, 62.43]
  scale: 1.1
- class: sugar_box
  xyz: [0.3572, 0.0954, 0.0]
  rpy_deg: [0.0, 0.0, -152.8]
  scale: 1.0
