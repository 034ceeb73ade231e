format: msdm-scene/1
name: hard_6000202
objects:
- class: bleach_cleanser
  xyz: [0.1394, 0.074, 0.0]
  rpy_deg: [0.0, 0.0, -135.84]
  scale: 1.0
- class: cracker_box
  xyz: [-0.01, 0.1004, 0.0]
  rpy_deg: [0.0, 0.0, 165.31]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2759, 0.2487, 0.0]
  rpy_deg: [0.0, 0.0, 95.96]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2771, 0.1006, 0.0]
  rpy_deg: [0.0, 0.0, -148.63]
  scale: 1.1
- class: mug
  xyz: [-0.1919, 0.2735, 0.0]
  rpy_deg: [0.0, 0.0, -48.63]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1048, 0.1334, 0.0]
  rpy_deg: [0.0, 0.01, -56.11]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3168, 0.3295, 0.0]
  rpy_deg: [0.0, -0.01, 61.31]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0502, 0.2946, 0.0]
  rpy_deg: [0.0, 0.0, -114.86]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0856, 0.3258, 0.0]
  rpy_deg: [0.0, 0.0, -163.32]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2784, 0.3134, 0.0]
  rpy_deg: [0.0, 0.0, -2.46]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1094, 0.3465, 0.0]
  rpy_deg: [0.0, 0.0, 79.77]
  scale: 1.0
- class: mug
  xyz: [0.2188, 0.3447, 0.0]
  rpy_deg: [0.0, 0.0, -26.06]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1639, 0.3425, 0.0]
  rpy_deg: [0.0, 0.0, 175.56]
  scale: 0.9
- class: mug
  xyz: [-0.35, 0.3115, 0.0]
  rpy_deg: [0.0, 0.0, -86.83]
  scale: 0.9
- class: chips_can
  xyz: [-0.2323, 0.1268, 0.0]
  rpy_deg: [0.0, 0.0, -68.62]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1041, 0.2305, 0.0]
  rpy_deg: [0.0, 0.0, -129.14]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3258, 0.0654, 0.0]
  rpy_deg: [0.0, 0.0, 32.15]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1199, 0.0481, 0.0]
  rpy_deg: [0.0, 0.0, 101.38]
  scale: 1.1
- class: sugar_box
  xyz: [0.3527, 0.1562, 0.0]
  rpy_deg: [0.0, 0.0, -12.24]
  scale: 0.9
- class: mug
  xyz: [0.1971, 0.2574, 0.0]
  rpy_deg: [0.0, 0.0, -69.87]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0082, 0.2715, 0.0]
  rpy_deg: [0.0, 0.0, -163.24]
  scale: 1.0
- class: chips_can
  xyz: [0.0809, 0.1599, 0.0]
  rpy_deg: [0.0, 0.0, -102.4]
  scale: 1.0
- class: chips_can
  xyz: [0.0634, 0.0477, 0.0]
  rpy_deg: [0.0, 0.0, -158.22]
  scale: 0.9
- class: chips_can
  xyz: [0.1809, 0.1621, 0.0]
  rpy_deg: [0.0, 0.0, 133.42]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0121, 0.3632, 0.0]
  rpy_deg: [0.0, 0.0, 77.84]
  scale: 0.9
