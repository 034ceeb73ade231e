format: msdm-scene/1
name: dense_1000054
objects:
- class: potted_meat_can
  xyz: [-0.2019, 0.1252, 0.0]
  rpy_deg: [0.0, 0.0, -168.31]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1299, 0.1682, 0.0]
  rpy_deg: [-0.01, 0.0, -65.22]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1111, 0.2721, 0.0]
  rpy_deg: [0.0, 0.0, -13.34]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1464, 0.0536, 0.0]
  rpy_deg: [0.0, 0.0, 111.84]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2832, 0.1679, 0.0]
  rpy_deg: [0.0, 0.0, -177.53]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2197, 0.3145, 0.0]
  rpy_deg: [0.0, 0.0, -55.15]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3186, 0.2345, 0.0]
  rpy_deg: [0.0, 0.0, -13.47]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2349, 0.3252, 0.0]
  rpy_deg: [0.0, 0.0, -6.93]
  scale: 1.1
- class: chips_can
  xyz: [0.1116, 0.2718, 0.0]
  rpy_deg: [0.0, 0.0, -156.68]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0639, 0.1941, 0.0]
  rpy_deg: [0.0, 0.0, -63.93]
  scale: 1.0
- class: pudding_box
  xyz: [0.0326, 0.1156, 0.0]
  rpy_deg: [0.0, 0.0, 130.8]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1057, 0.3491, 0.0]
  rpy_deg: [0.0, 0.0, 115.85]
  scale: 0.9
- class: mug
  xyz: [0.2272, 0.1569, 0.0]
  rpy_deg: [0.0, 0.0, -11.81]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2995, 0.0746, 0.0]
  rpy_deg: [0.0, 0.01, 41.11]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0094, 0.3129, 0.0]
  rpy_deg: [0.0, 0.0, 156.21]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1383, 0.067, 0.0]
  rpy_deg: [0.0, 0.0, 80.62]
  scale: 1.1
- class: mug
  xyz: [-0.2875, 0.0568, 0.0]
  rpy_deg: [0.0, 0.0, 54.42]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.3318, 0.28, 0.0]
  rpy_deg: [0.0, 0.0, -151.88]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3392, 0.3598, 0.0]
  rpy_deg: [0.0, 0.0, -89.14]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.19, 0.2347, 0.0]
  rpy_deg: [0.0, 0.0, 136.39]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3513, 0.1236, 0.0]
  rpy_deg: [0.0, 0.0, 165.14]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3615, 0.1506, 0.0]
  rpy_deg: [0.0, 0.0, 5.94]
  scale: 1.0
- class: sugar_box
  xyz: [0.0475, 0.3138, 0.0]
  rpy_deg: [0.0, 0.0, -11.18]
  scale: 0.9
- class: chips_can
  xyz: [-0.0527, 0.0562, 0.0]
  rpy_deg: [0.0, 0.0, -91.5]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0568, 0.195, 0.0]
  rpy_deg: [0.0, 0.0, -52.41]
  scale: 1.1
