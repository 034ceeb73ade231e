format: msdm-scene/1
name: random_1000018
objects:
- class: sugar_box
  xyz: [0.3791, 0.1222, 0.019]
  rpy_deg: [159.79, 89.99, -41.08]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1662, 0.1735, 0.0]
  rpy_deg: [0.0, 0.0, -23.58]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1073, 0.2777, 0.0]
  rpy_deg: [0.0, 0.0, 104.68]
  scale: 1.0
- class: sugar_box
  xyz: [0.2795, 0.3593, 0.0]
  rpy_deg: [0.0, -0.01, -58.59]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1147, 0.1929, 0.0]
  rpy_deg: [0.0, 0.0, -11.54]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0524, 0.1301, 0.0]
  rpy_deg: [0.0, 0.0, -171.12]
  scale: 1.1
