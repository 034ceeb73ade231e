format: msdm-scene/1
name: dense_1000069
objects:
- class: cracker_box
  xyz: [-0.1958, 0.3116, 0.0]
  rpy_deg: [0.0, 0.0, 1.54]
  scale: 1.0
- class: pudding_box
  xyz: [0.0888, 0.182, 0.0]
  rpy_deg: [0.0, 0.0, -48.17]
  scale: 0.9
- class: chips_can
  xyz: [-0.0272, 0.3427, 0.0]
  rpy_deg: [0.0, 0.0, 52.55]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3059, 0.1981, 0.0]
  rpy_deg: [0.0, 0.0, 126.93]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3026, 0.0902, 0.0]
  rpy_deg: [0.0, 0.0, -11.8]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0282, 0.0926, 0.0]
  rpy_deg: [0.0, 0.0, -148.5]
  scale: 0.9
- class: chips_can
  xyz: [-0.0819, 0.2298, 0.0]
  rpy_deg: [0.0, 0.0, 81.07]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.163, 0.2673, 0.0]
  rpy_deg: [0.0, 0.0, 80.04]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1886, 0.1819, 0.0]
  rpy_deg: [0.0, 0.0, -73.87]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1296, 0.1211, 0.0]
  rpy_deg: [0.0, 0.0, -7.39]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1366, 0.3293, 0.0]
  rpy_deg: [0.0, 0.0, 67.18]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0231, 0.2117, 0.0]
  rpy_deg: [0.0, 0.0, -12.42]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3039, 0.3281, 0.0]
  rpy_deg: [0.0, 0.0, -107.82]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3312, 0.339, 0.0]
  rpy_deg: [0.0, -0.01, 26.97]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3536, 0.1537, 0.0]
  rpy_deg: [0.0, 0.0, -175.24]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0692, 0.1004, 0.0]
  rpy_deg: [0.0, 0.0, -158.41]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1836, 0.0939, 0.0]
  rpy_deg: [0.0, 0.0, -53.44]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0678, 0.2775, 0.0]
  rpy_deg: [0.0, 0.0, -30.06]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2888, 0.0973, 0.0]
  rpy_deg: [0.0, 0.0, -60.59]
  scale: 1.0
- class: wood_block
  xyz: [0.2553, 0.2145, 0.0]
  rpy_deg: [0.0, 0.0, -125.56]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1124, 0.3187, 0.0]
  rpy_deg: [0.0, 0.0, -162.06]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2207, 0.0947, 0.0]
  rpy_deg: [0.0, 0.0, 14.15]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3717, 0.0683, 0.0]
  rpy_deg: [0.0, 0.0, 179.87]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3119, 0.2523, 0.0]
  rpy_deg: [0.0, 0.0, -63.83]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1431, 0.0507, 0.0]
  rpy_deg: [0.0, 0.0, 128.17]
  scale: 0.9
