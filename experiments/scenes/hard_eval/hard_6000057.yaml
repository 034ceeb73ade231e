format: msdm-scene/1
name: hard_6000057
objects:
- class: tomato_soup_can
  xyz: [-0.204, 0.31, 0.0]
  rpy_deg: [0.0, 0.0, -53.53]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.041, 0.2893, 0.0]
  rpy_deg: [0.0, 0.0, -62.11]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1322, 0.0883, 0.0]
  rpy_deg: [0.0, 0.0, 57.28]
  scale: 1.0
- class: windex_bottle
  xyz: [0.051, 0.1411, 0.0]
  rpy_deg: [0.0, 0.0, -126.39]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2778, 0.0848, 0.0]
  rpy_deg: [0.0, 0.0, 112.12]
  scale: 0.9
- class: windex_bottle
  xyz: [0.271, 0.0734, 0.0]
  rpy_deg: [0.0, 0.0, -144.0]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1275, 0.2828, 0.0]
  rpy_deg: [0.0, 0.0, -81.1]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1558, 0.1003, 0.0]
  rpy_deg: [0.0, 0.0, 150.0]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3561, 0.2964, 0.0]
  rpy_deg: [0.0, 0.0, 160.91]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3135, 0.3013, 0.0]
  rpy_deg: [0.0, 0.0, 45.96]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0749, 0.2425, 0.0]
  rpy_deg: [0.0, 0.0, -82.24]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2791, 0.3271, 0.0]
  rpy_deg: [0.0, 0.0, 94.6]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0475, 0.1244, 0.0]
  rpy_deg: [0.0, 0.0, -140.79]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0494, 0.3588, 0.0]
  rpy_deg: [0.0, 0.0, -7.74]
  scale: 1.0
- class: sugar_box
  xyz: [0.3449, 0.148, 0.0]
  rpy_deg: [0.0, 0.0, -11.59]
  scale: 1.0
- class: master_chef_can
  xyz: [0.216, 0.2857, 0.0]
  rpy_deg: [0.0, 0.0, 170.19]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1314, 0.3328, 0.0]
  rpy_deg: [0.0, 0.0, -7.45]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3359, 0.1474, 0.0]
  rpy_deg: [0.0, 0.0, 154.66]
  scale: 1.0
- class: sugar_box
  xyz: [0.0105, 0.057, 0.0]
  rpy_deg: [0.0, 0.0, 93.84]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2885, 0.253, 0.0]
  rpy_deg: [0.0, 0.0, -62.04]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0293, 0.266, 0.0]
  rpy_deg: [0.0, 0.01, 163.43]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2181, 0.1666, 0.0]
  rpy_deg: [0.0, 0.0, -75.99]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3765, 0.3113, 0.0]
  rpy_deg: [0.0, 0.0, -176.23]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1235, 0.3543, 0.0]
  rpy_deg: [0.0, 0.0, 39.59]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1817, 0.2346, 0.0]
  rpy_deg: [0.0, 0.0, -26.94]
  scale: 1.0
