format: msdm-scene/1
name: dense_1000022
objects:
- class: mustard_bottle
  xyz: [0.131, 0.1429, 0.0]
  rpy_deg: [0.0, 0.0, 93.83]
  scale: 0.9
- class: mug
  xyz: [0.3327, 0.3412, 0.0]
  rpy_deg: [0.0, 0.0, -104.25]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2676, 0.0831, 0.0]
  rpy_deg: [0.0, 0.0, 103.78]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3617, 0.3048, 0.0]
  rpy_deg: [0.0, 0.0, 40.97]
  scale: 0.9
- class: sugar_box
  xyz: [0.1713, 0.2822, 0.0]
  rpy_deg: [0.0, -0.01, 123.73]
  scale: 1.1
- class: wood_block
  xyz: [0.0618, 0.3005, 0.0]
  rpy_deg: [0.0, 0.0, -114.03]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2956, 0.2418, 0.0]
  rpy_deg: [0.0, 0.0, 131.19]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0725, 0.2393, 0.0]
  rpy_deg: [0.0, 0.0, -175.79]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0492, 0.3302, 0.0]
  rpy_deg: [0.0, 0.0, -150.79]
  scale: 1.0
- class: chips_can
  xyz: [-0.0721, 0.1208, 0.0]
  rpy_deg: [0.0, 0.0, -54.56]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.229, 0.1634, 0.0]
  rpy_deg: [0.0, 0.0, 13.11]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3358, 0.0385, 0.0]
  rpy_deg: [0.0, 0.0, 97.14]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3367, 0.1869, 0.0]
  rpy_deg: [0.0, 0.0, 31.38]
  scale: 1.1
- class: chips_can
  xyz: [-0.2245, 0.3384, 0.0]
  rpy_deg: [0.0, 0.0, -44.03]
  scale: 1.0
- class: mug
  xyz: [0.0188, 0.1052, 0.0]
  rpy_deg: [0.0, 0.0, 157.15]
  scale: 0.9
- class: wood_block
  xyz: [0.0105, 0.2022, 0.0]
  rpy_deg: [0.0, 0.0, 61.04]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1592, 0.0723, 0.0]
  rpy_deg: [0.0, 0.0, 116.61]
  scale: 1.1
- class: pudding_box
  xyz: [0.1199, 0.0761, 0.0]
  rpy_deg: [0.0, 0.0, -105.39]
  scale: 1.1
- class: pudding_box
  xyz: [0.2336, 0.1695, 0.0]
  rpy_deg: [0.0, 0.0, 42.34]
  scale: 1.1
- class: wood_block
  xyz: [-0.3383, 0.1104, 0.0]
  rpy_deg: [0.0, 0.0, -77.18]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1513, 0.1749, 0.0]
  rpy_deg: [0.0, -0.01, -116.88]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1737, 0.2422, 0.0]
  rpy_deg: [0.0, 0.0, -110.41]
  scale: 0.9
