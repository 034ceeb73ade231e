format: msdm-scene/1
name: hc_24_wall
objects:
- class: potted_meat_can
  xyz: [-0.0257, 0.3455, 0.0]
  rpy_deg: [0.0, 0.0, 185.03]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0802, 0.2435, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0253, 0.251, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0481, 0.1425, 0.0]
  rpy_deg: [0.0, 0.0, 127.91]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2886, 0.117, 0.0]
  rpy_deg: [0.0, 0.0, 4.32]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2221, 0.306, 0.0]
  rpy_deg: [0.0, 0.0, 348.64]
  scale: 1.0
