format: msdm-scene/1
name: random_1000066
objects:
- class: cracker_box
  xyz: [-0.1154, 0.2118, 0.0]
  rpy_deg: [0.0, 0.0, 41.47]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0369, 0.3503, 0.0]
  rpy_deg: [0.0, 0.0, 103.19]
  scale: 0.9
- class: mug
  xyz: [0.0946, 0.2066, 0.0]
  rpy_deg: [0.0, 0.0, 85.27]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3112, 0.1526, 0.0]
  rpy_deg: [0.0, 0.0, 72.46]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1831, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, -100.83]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1861, 0.1053, 0.0]
  rpy_deg: [0.0, 0.0, -13.18]
  scale: 0.9
