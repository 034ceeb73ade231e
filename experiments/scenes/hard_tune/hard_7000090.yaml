format: msdm-scene/1
name: hard_7000090
objects:
- class: chips_can
  xyz: [-0.2627, 0.0616, 0.0]
  rpy_deg: [0.0, 0.0, -162.59]
  scale: 1.1
- class: sugar_box
  xyz: [0.0764, 0.0903, 0.0]
  rpy_deg: [0.0, 0.0, 86.37]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3066, 0.2848, 0.0]
  rpy_deg: [0.0, 0.0, -53.36]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1409, 0.2602, 0.0]
  rpy_deg: [0.0, 0.01, -93.25]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2439, 0.1308, 0.0]
  rpy_deg: [0.0, 0.0, 89.83]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0794, 0.1028, 0.0]
  rpy_deg: [0.0, 0.0, 60.55]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0264, 0.2926, 0.0]
  rpy_deg: [0.0, 0.0, 155.64]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.203, 0.1407, 0.0]
  rpy_deg: [0.0, 0.0, 151.99]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2803, 0.2711, 0.0]
  rpy_deg: [0.0, 0.0, 99.99]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3301, 0.1155, 0.0]
  rpy_deg: [0.0, 0.0, -44.08]
  scale: 0.9
- class: chips_can
  xyz: [0.3554, 0.0419, 0.0]
  rpy_deg: [0.0, 0.0, -75.83]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3503, 0.1438, 0.0]
  rpy_deg: [0.0, 0.0, 23.59]
  scale: 0.9
- class: sugar_box
  xyz: [0.1273, 0.1778, 0.0]
  rpy_deg: [0.0, 0.0, -90.91]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0568, 0.344, 0.0]
  rpy_deg: [0.0, 0.0, -73.01]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.181, 0.3561, 0.0]
  rpy_deg: [0.0, 0.0, 111.86]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2192, 0.2593, 0.0]
  rpy_deg: [0.0, 0.0, -4.96]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0313, 0.2364, 0.0]
  rpy_deg: [0.0, 0.0, 113.29]
  scale: 1.0
- class: chips_can
  xyz: [0.1689, 0.0447, 0.0]
  rpy_deg: [0.0, 0.0, -43.13]
  scale: 0.9
- class: chips_can
  xyz: [0.2554, 0.0432, 0.0]
  rpy_deg: [0.0, 0.0, 112.76]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2348, 0.337, 0.0]
  rpy_deg: [0.0, 0.0, 106.82]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1308, 0.2509, 0.0]
  rpy_deg: [0.0, 0.0, -168.23]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1383, 0.3169, 0.0]
  rpy_deg: [0.0, 0.01, 131.92]
  scale: 0.9
- class: sugar_box
  xyz: [0.0261, 0.1502, 0.0]
  rpy_deg: [0.0, 0.0, -79.44]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0388, 0.3745, 0.0]
  rpy_deg: [0.0, 0.0, 88.97]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3536, 0.3237, 0.0]
  rpy_deg: [0.0, 0.0, 166.88]
  scale: 0.9
