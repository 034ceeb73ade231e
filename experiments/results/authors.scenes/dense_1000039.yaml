format: msdm-scene/1
name: dense_1000039
objects:
- class: wood_block
  xyz: [0.0583, 0.092, 0.0]
  rpy_deg: [0.0, 0.0, -27.04]
  scale: 0.9
- class: pudding_box
  xyz: [0.0002, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, 39.7]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1191, 0.303, 0.0]
  rpy_deg: [0.0, 0.0, 116.82]
  scale: 0.9
- class: pudding_box
  xyz: [0.2423, 0.2438, 0.0]
  rpy_deg: [0.0, 0.0, 167.96]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3549, 0.1394, 0.0]
  rpy_deg: [0.0, 0.0, -10.3]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.236, 0.2541, 0.0]
  rpy_deg: [0.0, 0.0, 111.67]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0643, 0.17, 0.0]
  rpy_deg: [0.0, 0.0, -146.91]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1111, 0.3164, 0.0]
  rpy_deg: [0.0, 0.0, -4.29]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1264, 0.0914, 0.0]
  rpy_deg: [0.0, 0.0, -174.27]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3552, 0.2184, 0.0]
  rpy_deg: [0.0, 0.0, 9.54]
  scale: 1.1
- class: pudding_box
  xyz: [0.1802, 0.1495, 0.0]
  rpy_deg: [0.0, 0.0, -117.43]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2565, 0.1011, 0.0]
  rpy_deg: [0.0, 0.0, 23.41]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0497, 0.2024, 0.0]
  rpy_deg: [0.0, 0.0, 140.14]
  scale: 1.1
- class: pudding_box
  xyz: [-0.144, 0.1983, 0.0]
  rpy_deg: [0.0, 0.0, 155.69]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2776, 0.0606, 0.0]
  rpy_deg: [0.0, 0.0, 5.37]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2735, 0.3395, 0.0]
  rpy_deg: [0.0, 0.0, 86.52]
  scale: 0.9
- class: wood_block
  xyz: [0.3335, 0.3317, 0.0]
  rpy_deg: [0.0, 0.0, 80.31]
  scale: 1.1
- class: mug
  xyz: [-0.3529, 0.0553, 0.0]
  rpy_deg: [0.0, 0.0, 117.91]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1737, 0.0854, 0.0]
  rpy_deg: [0.0, 0.0, 66.86]
  scale: 0.9
- class: sugar_box
  xyz: [0.1967, 0.3617, 0.0]
  rpy_deg: [0.0, 0.0, 82.05]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.153, 0.2196, 0.0]
  rpy_deg: [0.0, 0.0, -79.91]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.318, 0.2304, 0.0]
  rpy_deg: [0.0, 0.0, -96.75]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0377, 0.0681, 0.0]
  rpy_deg: [0.0, 0.0, 121.58]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2602, 0.2008, 0.0]
  rpy_deg: [0.0, 0.0, -71.13]
  scale: 1.0
- class: chips_can
  xyz: [-0.0308, 0.2566, 0.0]
  rpy_deg: [0.0, 0.0, -162.42]
  scale: 1.0
