format: msdm-scene/1
name: dense_1000028
objects:
- class: tomato_soup_can
  xyz: [0.1935, 0.1303, 0.0]
  rpy_deg: [0.0, 0.0, -76.15]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1142, 0.212, 0.0]
  rpy_deg: [0.0, 0.0, -74.11]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0042, 0.1179, 0.0]
  rpy_deg: [0.0, 0.0, 30.12]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.3082, 0.3266, 0.0]
  rpy_deg: [0.0, 0.0, -85.59]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2846, 0.1576, 0.0]
  rpy_deg: [0.0, 0.0, -164.49]
  scale: 1.1
- class: chips_can
  xyz: [0.2996, 0.2855, 0.0]
  rpy_deg: [0.0, 0.0, 63.36]
  scale: 0.9
- class: wood_block
  xyz: [-0.2267, 0.154, 0.0]
  rpy_deg: [0.0, 0.0, -164.88]
  scale: 1.1
- class: pudding_box
  xyz: [0.0709, 0.2582, 0.0]
  rpy_deg: [0.0, 0.0, 52.13]
  scale: 0.9
- class: mug
  xyz: [0.0969, 0.1018, 0.0]
  rpy_deg: [0.0, 0.0, 80.13]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1533, 0.0383, 0.0]
  rpy_deg: [0.0, 0.0, 125.8]
  scale: 0.9
- class: wood_block
  xyz: [-0.35, 0.1914, 0.0]
  rpy_deg: [0.0, 0.0, -98.77]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0258, 0.038, 0.0]
  rpy_deg: [0.0, 0.0, 74.92]
  scale: 1.0
- class: wood_block
  xyz: [-0.1691, 0.3065, 0.0]
  rpy_deg: [0.0, 0.0, -105.08]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.3372, 0.0805, 0.0]
  rpy_deg: [0.0, 0.0, 70.55]
  scale: 1.1
- class: mug
  xyz: [0.1884, 0.3338, 0.0]
  rpy_deg: [0.0, 0.0, -74.8]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1475, 0.0669, 0.0]
  rpy_deg: [0.0, 0.0, -12.09]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0273, 0.2053, 0.0]
  rpy_deg: [0.0, 0.0, -150.74]
  scale: 0.9
- class: mug
  xyz: [-0.0762, 0.1395, 0.0]
  rpy_deg: [0.0, 0.0, 169.07]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0752, 0.3269, 0.0]
  rpy_deg: [0.0, 0.0, -168.51]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0337, 0.3552, 0.0]
  rpy_deg: [0.0, 0.0, 61.63]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2482, 0.0465, 0.0]
  rpy_deg: [0.0, 0.0, -166.78]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1436, 0.1954, 0.0]
  rpy_deg: [0.0, 0.0, -123.42]
  scale: 0.9
- class: pudding_box
  xyz: [0.3643, 0.264, 0.0]
  rpy_deg: [0.0, 0.0, -9.1]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.3487, 0.0612, 0.0]
  rpy_deg: [0.0, 0.0, 113.5]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2463, 0.0353, 0.0]
  rpy_deg: [0.0, 0.0, -140.51]
  scale: 0.9
