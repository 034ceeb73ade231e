format: msdm-scene/1
name: hard_6000081
objects:
- class: tomato_soup_can
  xyz: [-0.2527, 0.3138, 0.0]
  rpy_deg: [0.0, 0.0, 97.74]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0473, 0.3277, 0.0]
  rpy_deg: [0.0, 0.0, -106.1]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2036, 0.1033, 0.0]
  rpy_deg: [0.0, 0.0, 27.59]
  scale: 1.1
- class: wood_block
  xyz: [0.1217, 0.0654, 0.0]
  rpy_deg: [0.0, 0.0, -75.68]
  scale: 1.1
- class: sugar_box
  xyz: [0.0553, 0.1545, 0.0]
  rpy_deg: [0.0, 0.0, 62.1]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2914, 0.235, 0.0]
  rpy_deg: [0.0, 0.0, 162.54]
  scale: 1.0
- class: sugar_box
  xyz: [0.2424, 0.0705, 0.0]
  rpy_deg: [0.0, 0.0, -175.46]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0671, 0.3337, 0.0]
  rpy_deg: [0.0, 0.0, -157.91]
  scale: 1.0
- class: wood_block
  xyz: [-0.0393, 0.0819, 0.0]
  rpy_deg: [0.0, 0.0, -157.21]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2723, 0.2618, 0.0]
  rpy_deg: [0.0, 0.0, -38.39]
  scale: 1.0
- class: chips_can
  xyz: [-0.3246, 0.1206, 0.0]
  rpy_deg: [0.0, 0.0, 130.99]
  scale: 1.0
- class: mug
  xyz: [0.144, 0.2582, 0.0]
  rpy_deg: [0.0, 0.0, 37.74]
  scale: 1.0
- class: pudding_box
  xyz: [0.3115, 0.3299, 0.0]
  rpy_deg: [0.0, 0.0, 43.4]
  scale: 0.9
- class: cracker_box
  xyz: [0.2395, 0.1527, 0.0]
  rpy_deg: [0.0, 0.0, 93.82]
  scale: 1.0
- class: chips_can
  xyz: [0.3177, 0.067, 0.0]
  rpy_deg: [0.0, 0.0, -72.33]
  scale: 1.1
- class: mug
  xyz: [0.2374, 0.3147, 0.0]
  rpy_deg: [0.0, 0.0, 132.2]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1188, 0.2556, 0.0]
  rpy_deg: [0.0, 0.01, -123.48]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0682, 0.161, 0.0]
  rpy_deg: [0.0, -0.01, 113.43]
  scale: 0.9
- class: mug
  xyz: [0.0373, 0.245, 0.0]
  rpy_deg: [0.0, 0.0, 117.73]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3251, 0.0387, 0.0]
  rpy_deg: [0.0, 0.0, -94.52]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3221, 0.3321, 0.0]
  rpy_deg: [0.0, 0.0, -179.16]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1526, 0.357, 0.0]
  rpy_deg: [0.0, 0.0, -88.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3231, 0.2341, 0.0]
  rpy_deg: [0.0, 0.0, -57.66]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.142, 0.3641, 0.0]
  rpy_deg: [0.0, 0.0, -80.82]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2207, 0.2424, 0.0]
  rpy_deg: [0.0, 0.0, 73.5]
  scale: 0.9
