format: msdm-scene/1
name: random_1000068
objects:
- class: pudding_box
  xyz: [0.1369, 0.3239, 0.0]
  rpy_deg: [0.0, 0.0, 16.05]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.014, 0.1826, 0.0]
  rpy_deg: [0.0, 0.0, 87.44]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.244, 0.0844, 0.0]
  rpy_deg: [0.0, 0.0, 17.55]
  scale: 1.1
- class: chips_can
  xyz: [-0.298, 0.1379, 0.0]
  rpy_deg: [0.0, 0.0, 133.01]
  scale: 1.1
- class: sugar_box
  xyz: [0.2057, 0.208, 0.0]
  rpy_deg: [0.0, 0.0, -88.33]
  scale: 1.0
- class: chips_can
  xyz: [-0.2018, 0.1275, 0.0]
  rpy_deg: [0.0, 0.0, 43.16]
  scale: 0.9
- class: master_chef_can
  xyz: [0.3463, 0.0866, 0.0]
  rpy_deg: [0.0, 0.0, 121.54]
  scale: 0.9
