format: msdm-scene/1
name: random_1000062
objects:
- class: windex_bottle
  xyz: [0.2091, 0.3139, 0.0]
  rpy_deg: [0.0, 0.0, -176.54]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1331, 0.1258, 0.0]
  rpy_deg: [0.0, 0.01, -53.6]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2287, 0.2849, 0.0]
  rpy_deg: [0.0, 0.0, -121.81]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1338, 0.1564, 0.0]
  rpy_deg: [0.0, 0.01, 14.06]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0116, 0.2664, 0.0]
  rpy_deg: [0.0, 0.0, 29.94]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.263, 0.1236, 0.0]
  rpy_deg: [0.0, 0.0, -58.33]
  scale: 1.1
- class: pudding_box
  xyz: [0.2946, 0.1561, 0.0]
  rpy_deg: [0.0, 0.0, -134.61]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0403, 0.1115, 0.0]
  rpy_deg: [0.0, 0.0, -166.32]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3157, 0.3206, 0.0]
  rpy_deg: [0.0, 0.0, 141.23]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1118, 0.3795, 0.0325]
  rpy_deg: [89.96, -4.07, 23.39]
  scale: 1.0
- class: gelatin_box
  xyz: [0.333, 0.2227, 0.0]
  rpy_deg: [0.0, 0.0, -51.71]
  scale: 1.0
- class: sugar_box
  xyz: [-0.172, 0.1996, 0.0]
  rpy_deg: [0.0, 0.0, 169.15]
  scale: 1.0
- class: sugar_box
  xyz: [0.2112, 0.0655, 0.0]
  rpy_deg: [-0.01, 0.0, 173.12]
  scale: 1.1
