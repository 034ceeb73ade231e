format: msdm-scene/1
name: dense_1000057
objects:
- class: windex_bottle
  xyz: [-0.3008, 0.0663, 0.0]
  rpy_deg: [0.0, 0.0, 61.63]
  scale: 1.0
- class: pudding_box
  xyz: [0.0302, 0.1423, 0.0]
  rpy_deg: [0.0, 0.0, 178.59]
  scale: 1.0
- class: mug
  xyz: [0.339, 0.1438, 0.0]
  rpy_deg: [0.0, 0.0, -84.99]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1903, 0.2563, 0.0]
  rpy_deg: [0.0, 0.0, -178.68]
  scale: 1.0
- class: cracker_box
  xyz: [0.27, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, -50.03]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.1789, 0.0956, 0.0]
  rpy_deg: [0.0, 0.0, 153.33]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1633, 0.3337, 0.0]
  rpy_deg: [0.0, 0.0, 13.74]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0768, 0.2288, 0.0]
  rpy_deg: [0.0, 0.0, 179.21]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3551, 0.2104, 0.0]
  rpy_deg: [0.0, 0.0, 17.82]
  scale: 0.9
- class: sugar_box
  xyz: [0.2911, 0.0728, 0.0]
  rpy_deg: [0.0, 0.0, -141.43]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0353, 0.3343, 0.0]
  rpy_deg: [0.0, 0.0, 148.33]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0246, 0.2366, 0.0]
  rpy_deg: [0.0, -0.02, -73.71]
  scale: 1.0
- class: chips_can
  xyz: [-0.2685, 0.3371, 0.0]
  rpy_deg: [0.0, 0.0, -11.74]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2526, 0.1744, 0.0]
  rpy_deg: [0.0, 0.0, -118.25]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1322, 0.2197, 0.0]
  rpy_deg: [0.0, 0.0, -164.44]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1698, 0.1069, 0.0]
  rpy_deg: [0.0, 0.0, 11.21]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.046, 0.0843, 0.0]
  rpy_deg: [0.0, 0.0, -6.34]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0659, 0.3196, 0.0]
  rpy_deg: [0.0, 0.0, 9.25]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1849, 0.3395, 0.0]
  rpy_deg: [0.0, 0.0, -135.29]
  scale: 1.1
- class: pudding_box
  xyz: [0.0799, 0.0894, 0.0]
  rpy_deg: [0.0, 0.0, -32.79]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2754, 0.2625, 0.0]
  rpy_deg: [0.0, 0.0, -132.15]
  scale: 0.9
- class: chips_can
  xyz: [0.2482, 0.3531, 0.0]
  rpy_deg: [0.0, 0.0, 109.91]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1079, 0.0675, 0.0]
  rpy_deg: [0.0, 0.0, -3.01]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1103, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 61.46]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2268, 0.0348, 0.0]
  rpy_deg: [0.0, 0.0, -154.83]
  scale: 0.9
