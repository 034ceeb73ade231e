format: msdm-scene/1
name: hard_7000252
objects:
- class: gelatin_box
  xyz: [-0.0458, 0.3553, 0.0]
  rpy_deg: [0.0, 0.0, -78.93]
  scale: 1.1
- class: chips_can
  xyz: [-0.1084, 0.13, 0.0]
  rpy_deg: [0.0, 0.0, -74.86]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1739, 0.1346, 0.0]
  rpy_deg: [0.0, 0.0, -144.14]
  scale: 1.0
- class: sugar_box
  xyz: [0.0116, 0.0766, 0.0]
  rpy_deg: [0.0, 0.0, -176.57]
  scale: 1.1
- class: wood_block
  xyz: [-0.1793, 0.0748, 0.0]
  rpy_deg: [0.0, 0.0, -142.74]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.3424, 0.1364, 0.0]
  rpy_deg: [0.0, 0.0, 151.08]
  scale: 1.0
- class: sugar_box
  xyz: [0.1304, 0.0697, 0.0]
  rpy_deg: [0.0, 0.0, -137.58]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2856, 0.0686, 0.0]
  rpy_deg: [0.0, 0.0, 139.25]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1777, 0.2634, 0.0]
  rpy_deg: [0.0, 0.0, 90.58]
  scale: 1.0
- class: sugar_box
  xyz: [0.2651, 0.1297, 0.0]
  rpy_deg: [0.0, 0.0, 155.77]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1318, 0.3071, 0.0]
  rpy_deg: [0.0, 0.0, 49.11]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3075, 0.2636, 0.0]
  rpy_deg: [0.0, 0.0, -77.27]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0356, 0.2731, 0.0]
  rpy_deg: [0.0, 0.0, -157.7]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2178, 0.1489, 0.0]
  rpy_deg: [0.0, 0.0, 133.92]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3019, 0.2729, 0.0]
  rpy_deg: [0.0, 0.0, 161.37]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.3343, 0.1431, 0.0]
  rpy_deg: [0.0, 0.0, 27.63]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2436, 0.3529, 0.0]
  rpy_deg: [0.0, 0.0, 41.43]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1051, 0.3416, 0.0]
  rpy_deg: [0.0, 0.0, -132.49]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2323, 0.2542, 0.0]
  rpy_deg: [0.0, 0.0, -88.84]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.3356, 0.0424, 0.0]
  rpy_deg: [0.0, 0.0, -86.95]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3566, 0.3291, 0.0]
  rpy_deg: [0.0, 0.0, -157.18]
  scale: 1.1
- class: chips_can
  xyz: [0.218, 0.053, 0.0]
  rpy_deg: [0.0, 0.0, -55.91]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0846, 0.0592, 0.0]
  rpy_deg: [0.0, 0.0, -55.4]
  scale: 1.0
- class: mug
  xyz: [-0.3573, 0.3285, 0.0]
  rpy_deg: [0.0, 0.0, -94.17]
  scale: 0.9
- class: cracker_box
  xyz: [0.0288, 0.1626, 0.0]
  rpy_deg: [0.0, -0.01, 82.96]
  scale: 0.9
