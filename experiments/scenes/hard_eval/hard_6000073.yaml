format: msdm-scene/1
name: hard_6000073
objects:
- class: mustard_bottle
  xyz: [0.146, 0.1325, 0.0]
  rpy_deg: [0.0, 0.0, -83.19]
  scale: 1.0
- class: pudding_box
  xyz: [0.0423, 0.2721, 0.0]
  rpy_deg: [0.0, 0.0, -45.65]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2341, 0.1037, 0.0]
  rpy_deg: [0.0, 0.0, 93.54]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0891, 0.1363, 0.0]
  rpy_deg: [0.0, 0.0, 94.83]
  scale: 0.9
- class: wood_block
  xyz: [0.295, 0.1018, 0.0]
  rpy_deg: [0.0, 0.0, -156.2]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3155, 0.2518, 0.0]
  rpy_deg: [0.0, 0.0, -51.18]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3078, 0.0452, 0.0]
  rpy_deg: [0.0, 0.0, 84.05]
  scale: 0.9
- class: pudding_box
  xyz: [0.2415, 0.3264, 0.0]
  rpy_deg: [0.0, 0.01, -65.97]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3385, 0.262, 0.0]
  rpy_deg: [0.0, 0.0, 25.08]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3059, 0.1223, 0.0]
  rpy_deg: [0.0, 0.0, -9.06]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1323, 0.0534, 0.0]
  rpy_deg: [0.0, 0.0, 99.08]
  scale: 1.1
- class: sugar_box
  xyz: [0.3569, 0.1506, 0.0]
  rpy_deg: [0.0, 0.0, -161.11]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2946, 0.3583, 0.0]
  rpy_deg: [0.0, 0.0, -103.7]
  scale: 0.9
- class: wood_block
  xyz: [0.0198, 0.0653, 0.0]
  rpy_deg: [0.0, 0.0, -79.27]
  scale: 0.9
- class: mug
  xyz: [-0.106, 0.2696, 0.0]
  rpy_deg: [0.0, 0.0, 17.85]
  scale: 1.1
- class: mug
  xyz: [-0.2512, 0.2855, 0.0]
  rpy_deg: [0.0, 0.0, -17.59]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1585, 0.2765, 0.0]
  rpy_deg: [0.0, 0.0, 29.87]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0569, 0.3542, 0.0]
  rpy_deg: [0.0, 0.0, -113.03]
  scale: 1.0
- class: chips_can
  xyz: [0.1602, 0.0502, 0.0]
  rpy_deg: [0.0, 0.0, -60.6]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0947, 0.3661, 0.0]
  rpy_deg: [0.0, 0.0, 104.73]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2017, 0.2279, 0.0]
  rpy_deg: [0.0, 0.0, -86.65]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2071, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, 33.18]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0381, 0.1626, 0.0]
  rpy_deg: [0.0, 0.0, -88.77]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1736, 0.3522, 0.0]
  rpy_deg: [0.0, 0.0, 135.37]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0144, 0.3174, 0.0]
  rpy_deg: [0.0, 0.0, 152.68]
  scale: 1.0
