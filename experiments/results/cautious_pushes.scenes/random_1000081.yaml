format: msdm-scene/1
name: random_1000081
objects:
- class: tuna_fish_can
  xyz: [-0.1272, 0.2074, 0.0]
  rpy_deg: [0.0, 0.0, -177.14]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3335, 0.1209, 0.0]
  rpy_deg: [0.0, 0.0, 30.34]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1937, 0.1712, 0.0154]
  rpy_deg: [-160.73, 89.99, 24.08]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0343, 0.296, 0.0225]
  rpy_deg: [176.65, 89.99, -34.45]
  scale: 0.9
- class: wood_block
  xyz: [0.1532, 0.285, 0.0]
  rpy_deg: [0.0, 0.0, -128.84]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1534, 0.2923, 0.0]
  rpy_deg: [0.0, 0.0, -70.42]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0815, 0.1297, 0.0]
  rpy_deg: [0.0, 0.0, 41.48]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3321, 0.319, 0.0]
  rpy_deg: [0.0, 0.0, 132.03]
  scale: 0.9
- class: master_chef_can
  xyz: [0.0082, 0.1731, 0.0]
  rpy_deg: [0.0, 0.0, 116.64]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.3105, 0.2811, 0.0]
  rpy_deg: [0.0, 0.0, 97.94]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1957, 0.1724, 0.0]
  rpy_deg: [0.0, 0.0, -67.09]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1891, 0.0668, 0.0]
  rpy_deg: [0.0, 0.0, -83.4]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.035, 0.0652, 0.0]
  rpy_deg: [0.0, 0.0, 119.34]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1023, 0.0889, 0.0]
  rpy_deg: [0.0, 0.0, 168.67]
  scale: 1.1
