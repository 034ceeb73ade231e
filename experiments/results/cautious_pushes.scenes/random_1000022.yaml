format: msdm-scene/1
name: random_1000022
objects:
- class: mustard_bottle
  xyz: [0.131, 0.1429, 0.0]
  rpy_deg: [0.0, 0.0, 93.83]
  scale: 0.9
- class: mug
  xyz: [0.281, 0.0811, 0.0]
  rpy_deg: [0.0, 0.0, 103.78]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2511, 0.2826, 0.0]
  rpy_deg: [0.0, 0.0, 154.77]
  scale: 0.9
- class: chips_can
  xyz: [-0.1738, 0.0498, 0.0]
  rpy_deg: [0.0, 0.0, 54.04]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.29, 0.1755, 0.0]
  rpy_deg: [0.0, 0.0, -100.55]
  scale: 1.1
- class: wood_block
  xyz: [-0.1677, 0.1588, 0.0]
  rpy_deg: [0.0, 0.0, -35.9]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0621, 0.3225, 0.0]
  rpy_deg: [0.0, 0.0, -3.22]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3493, 0.1865, 0.0]
  rpy_deg: [0.0, 0.0, -168.41]
  scale: 1.1
- class: chips_can
  xyz: [0.2164, 0.2111, 0.0]
  rpy_deg: [0.0, 0.0, -156.25]
  scale: 1.1
- class: mug
  xyz: [-0.2686, 0.0737, 0.0]
  rpy_deg: [0.0, 0.0, 27.17]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.324, 0.3045, 0.0]
  rpy_deg: [0.0, 0.0, 146.51]
  scale: 0.9
