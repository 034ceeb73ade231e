format: msdm-scene/1
name: hard_7000181
objects:
- class: cracker_box
  xyz: [-0.1247, 0.0894, 0.0]
  rpy_deg: [0.0, 0.0, 104.37]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2583, 0.1324, 0.0]
  rpy_deg: [0.0, 0.0, 75.21]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2107, 0.1386, 0.0]
  rpy_deg: [0.0, 0.0, -113.54]
  scale: 1.0
- class: mug
  xyz: [0.1624, 0.2696, 0.0]
  rpy_deg: [0.0, 0.0, -168.02]
  scale: 1.1
- class: cracker_box
  xyz: [0.0318, 0.1009, 0.0]
  rpy_deg: [0.0, 0.0, 158.96]
  scale: 1.0
- class: wood_block
  xyz: [0.3226, 0.0718, 0.0]
  rpy_deg: [0.0, 0.0, 139.33]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1346, 0.2658, 0.0]
  rpy_deg: [0.0, 0.0, -42.96]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0035, 0.3164, 0.0]
  rpy_deg: [0.0, 0.0, 81.47]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3255, 0.2407, 0.0]
  rpy_deg: [0.0, 0.0, 127.02]
  scale: 1.1
- class: chips_can
  xyz: [0.1582, 0.0655, 0.0]
  rpy_deg: [0.0, 0.0, 141.14]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3611, 0.1268, 0.0]
  rpy_deg: [0.0, 0.0, -13.76]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2304, 0.2974, 0.0]
  rpy_deg: [0.0, 0.0, 21.81]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0372, 0.2626, 0.0]
  rpy_deg: [0.0, 0.0, -116.85]
  scale: 1.1
- class: chips_can
  xyz: [-0.2977, 0.0471, 0.0]
  rpy_deg: [0.0, 0.0, 149.78]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3361, 0.2791, 0.0]
  rpy_deg: [0.0, 0.0, 11.22]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2381, 0.3059, 0.0]
  rpy_deg: [0.0, 0.0, -73.6]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3424, 0.3001, 0.0]
  rpy_deg: [0.0, 0.0, 145.76]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1228, 0.3483, 0.0]
  rpy_deg: [0.0, 0.0, -81.52]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2638, 0.2423, 0.0]
  rpy_deg: [0.0, 0.0, -55.4]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0909, 0.3569, 0.0]
  rpy_deg: [0.0, 0.0, 115.94]
  scale: 1.1
- class: sugar_box
  xyz: [0.1049, 0.1036, 0.0]
  rpy_deg: [0.0, 0.0, 147.47]
  scale: 1.0
- class: sugar_box
  xyz: [0.3333, 0.1706, 0.0]
  rpy_deg: [0.0, 0.0, -71.88]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.052, 0.2451, 0.0]
  rpy_deg: [0.0, 0.0, -124.99]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2932, 0.3374, 0.0]
  rpy_deg: [-0.01, 0.0, 175.66]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1631, 0.3527, 0.0]
  rpy_deg: [0.0, 0.0, 152.29]
  scale: 0.9
