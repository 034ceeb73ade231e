format: msdm-scene/1
name: hard_6000086
objects:
- class: potted_meat_can
  xyz: [0.2231, 0.2862, 0.0]
  rpy_deg: [0.0, 0.0, 174.97]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2806, 0.1481, 0.0]
  rpy_deg: [0.0, 0.0, -3.19]
  scale: 0.9
- class: wood_block
  xyz: [0.1234, 0.1119, 0.0]
  rpy_deg: [0.0, 0.0, -54.72]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0056, 0.3166, 0.0]
  rpy_deg: [0.0, 0.0, 166.76]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0423, 0.0961, 0.0]
  rpy_deg: [0.0, 0.0, 34.55]
  scale: 1.1
- class: windex_bottle
  xyz: [0.3074, 0.0744, 0.0]
  rpy_deg: [0.0, 0.0, -68.07]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2101, 0.3155, 0.0]
  rpy_deg: [0.0, 0.0, -29.22]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1227, 0.3414, 0.0]
  rpy_deg: [0.0, 0.0, -69.9]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1347, 0.0764, 0.0]
  rpy_deg: [0.0, 0.0, -23.88]
  scale: 1.1
- class: chips_can
  xyz: [0.0108, 0.1544, 0.0]
  rpy_deg: [0.0, 0.0, -52.08]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1177, 0.3185, 0.0]
  rpy_deg: [0.0, 0.0, 1.88]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2843, 0.2551, 0.0]
  rpy_deg: [0.0, 0.0, 137.97]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3195, 0.2933, 0.0]
  rpy_deg: [0.0, 0.0, 97.42]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0318, 0.2606, 0.0]
  rpy_deg: [0.0, 0.01, 157.94]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3239, 0.3104, 0.0]
  rpy_deg: [0.0, 0.0, 164.59]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1497, 0.2567, 0.0]
  rpy_deg: [0.0, 0.0, -130.26]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1793, 0.2389, 0.0]
  rpy_deg: [0.0, 0.0, 35.72]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2881, 0.0506, 0.0]
  rpy_deg: [0.0, 0.01, -45.18]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2292, 0.1481, 0.0]
  rpy_deg: [0.0, 0.0, 135.7]
  scale: 0.9
- class: pudding_box
  xyz: [0.3029, 0.3587, 0.0]
  rpy_deg: [0.0, 0.0, -76.29]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3698, 0.3203, 0.0]
  rpy_deg: [0.0, 0.0, 159.58]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0685, 0.2421, 0.0]
  rpy_deg: [0.0, 0.0, -15.49]
  scale: 0.9
- class: sugar_box
  xyz: [0.0328, 0.0607, 0.0]
  rpy_deg: [0.0, 0.0, 8.08]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1619, 0.1624, 0.0]
  rpy_deg: [0.0, 0.0, -84.97]
  scale: 0.9
- class: chips_can
  xyz: [0.2101, 0.0539, 0.0]
  rpy_deg: [0.0, 0.0, 39.37]
  scale: 0.9
