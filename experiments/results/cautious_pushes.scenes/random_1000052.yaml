format: msdm-scene/1
name: random_1000052
objects:
- class: mustard_bottle
  xyz: [0.1019, 0.189, 0.0]
  rpy_deg: [0.0, 0.0, 0.42]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3133, 0.0928, 0.0]
  rpy_deg: [0.0, 0.0, 0.18]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2547, 0.2655, 0.0]
  rpy_deg: [0.0, 0.0, 72.52]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0879, 0.1762, 0.0]
  rpy_deg: [0.0, 0.0, 24.16]
  scale: 1.1
- class: sugar_box
  xyz: [0.3242, 0.2336, 0.0]
  rpy_deg: [0.0, 0.0, 105.07]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1462, 0.079, 0.0]
  rpy_deg: [0.0, 0.0, 116.28]
  scale: 1.0
