format: msdm-scene/1
name: hard_7000092
objects:
- class: tuna_fish_can
  xyz: [-0.2185, 0.2609, 0.0]
  rpy_deg: [0.0, 0.0, 18.55]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0989, 0.2783, 0.0]
  rpy_deg: [0.0, 0.0, -52.83]
  scale: 1.0
- class: pudding_box
  xyz: [0.0298, 0.3356, 0.0]
  rpy_deg: [0.0, 0.0, 42.5]
  scale: 1.1
- class: cracker_box
  xyz: [0.2655, 0.101, 0.0]
  rpy_deg: [0.0, 0.0, -137.22]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2641, 0.2664, 0.0]
  rpy_deg: [0.0, 0.0, 145.85]
  scale: 0.9
- class: cracker_box
  xyz: [0.0034, 0.1125, 0.0]
  rpy_deg: [0.0, 0.0, 71.09]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.286, 0.075, 0.0]
  rpy_deg: [0.0, 0.0, -134.57]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1632, 0.0716, 0.0]
  rpy_deg: [0.0, 0.0, 140.23]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2888, 0.3408, 0.0]
  rpy_deg: [0.0, 0.0, -112.56]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.159, 0.3464, 0.0]
  rpy_deg: [0.0, 0.0, 112.91]
  scale: 1.1
- class: wood_block
  xyz: [0.1592, 0.0667, 0.0]
  rpy_deg: [0.0, 0.0, -178.63]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1567, 0.333, 0.0]
  rpy_deg: [0.0, 0.0, 143.3]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1247, 0.1645, 0.0]
  rpy_deg: [0.0, 0.0, 75.9]
  scale: 1.0
- class: chips_can
  xyz: [0.112, 0.1571, 0.0]
  rpy_deg: [0.0, 0.0, 163.72]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1145, 0.262, 0.0]
  rpy_deg: [0.0, 0.0, -28.28]
  scale: 1.0
- class: mug
  xyz: [0.0005, 0.2503, 0.0]
  rpy_deg: [0.0, 0.0, 114.12]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3407, 0.2323, 0.0]
  rpy_deg: [0.0, 0.0, 80.65]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.334, 0.3319, 0.0]
  rpy_deg: [0.0, 0.0, -69.14]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3331, 0.2544, 0.0]
  rpy_deg: [0.0, 0.0, 139.82]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2117, 0.2692, 0.0]
  rpy_deg: [0.0, 0.0, 154.87]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2313, 0.1493, 0.0]
  rpy_deg: [0.0, 0.0, 120.53]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0734, 0.0599, 0.0]
  rpy_deg: [0.0, 0.0, 94.74]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0759, 0.3752, 0.0]
  rpy_deg: [0.0, 0.0, -82.28]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2434, 0.3468, 0.0]
  rpy_deg: [0.0, 0.0, -48.17]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3351, 0.2771, 0.0]
  rpy_deg: [0.0, 0.0, -94.84]
  scale: 0.9
