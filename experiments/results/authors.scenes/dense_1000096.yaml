format: msdm-scene/1
name: dense_1000096
objects:
- class: bleach_cleanser
  xyz: [0.3238, 0.2257, 0.0]
  rpy_deg: [0.0, 0.0, -68.98]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3095, 0.1435, 0.0]
  rpy_deg: [0.0, 0.0, 148.97]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2003, 0.2632, 0.0]
  rpy_deg: [0.0, 0.0, -46.28]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2135, 0.1203, 0.0]
  rpy_deg: [0.0, 0.0, 178.39]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0264, 0.2215, 0.0]
  rpy_deg: [0.0, 0.0, -53.88]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3363, 0.321, 0.0]
  rpy_deg: [0.0, 0.0, 150.17]
  scale: 1.1
- class: mug
  xyz: [-0.2123, 0.3242, 0.0]
  rpy_deg: [0.0, 0.0, -58.69]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1165, 0.0801, 0.0]
  rpy_deg: [0.0, 0.0, -68.58]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2723, 0.0728, 0.0]
  rpy_deg: [0.0, 0.0, 47.71]
  scale: 1.0
- class: pudding_box
  xyz: [0.018, 0.1022, 0.0]
  rpy_deg: [0.0, 0.0, -136.39]
  scale: 1.1
- class: mug
  xyz: [0.0805, 0.1751, 0.0]
  rpy_deg: [0.0, 0.0, -14.38]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1099, 0.2673, 0.0]
  rpy_deg: [0.0, 0.0, 60.55]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3544, 0.1044, 0.0]
  rpy_deg: [0.0, 0.0, 160.25]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0403, 0.3364, 0.0]
  rpy_deg: [0.0, 0.0, -141.51]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1498, 0.17, 0.0]
  rpy_deg: [0.0, 0.0, -0.18]
  scale: 1.0
- class: sugar_box
  xyz: [0.2592, 0.0555, 0.0]
  rpy_deg: [0.0, 0.0, -65.52]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3071, 0.2333, 0.0]
  rpy_deg: [0.0, 0.0, 114.4]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0818, 0.2713, 0.0]
  rpy_deg: [0.0, 0.0, -129.62]
  scale: 1.1
- class: chips_can
  xyz: [-0.3574, 0.3269, 0.0]
  rpy_deg: [0.0, 0.0, -8.44]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2948, 0.3387, 0.0]
  rpy_deg: [0.0, 0.0, 3.66]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1998, 0.1405, 0.0]
  rpy_deg: [0.0, 0.0, -166.84]
  scale: 0.9
- class: sugar_box
  xyz: [0.1111, 0.3431, 0.0]
  rpy_deg: [0.0, 0.0, 156.79]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2949, 0.3248, 0.0]
  rpy_deg: [0.0, 0.01, -34.43]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1437, 0.0743, 0.0]
  rpy_deg: [0.0, 0.0, 10.96]
  scale: 1.0
- class: chips_can
  xyz: [0.1802, 0.3539, 0.0]
  rpy_deg: [0.0, 0.0, -15.59]
  scale: 0.9
