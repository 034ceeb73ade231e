format: msdm-scene/1
name: random_1000065
objects:
- class: master_chef_can
  xyz: [0.3366, 0.315, 0.0]
  rpy_deg: [0.0, 0.0, -48.87]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1809, 0.2375, 0.0]
  rpy_deg: [0.0, 0.0, -59.73]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2652, 0.0664, 0.0326]
  rpy_deg: [90.0, -3.86, 125.94]
  scale: 1.0
