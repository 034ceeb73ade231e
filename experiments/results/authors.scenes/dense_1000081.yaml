format: msdm-scene/1
name: dense_1000081
objects:
- class: tuna_fish_can
  xyz: [-0.1257, 0.2072, 0.0]
  rpy_deg: [0.0, 0.0, -177.14]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2317, 0.2226, 0.0]
  rpy_deg: [0.0, 0.0, 142.04]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3224, 0.2342, 0.0]
  rpy_deg: [0.0, 0.0, 12.81]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3384, 0.1032, 0.0]
  rpy_deg: [0.0, 0.0, 140.42]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0028, 0.3231, 0.0]
  rpy_deg: [0.0, 0.0, -158.42]
  scale: 1.1
- class: wood_block
  xyz: [0.1055, 0.1329, 0.0]
  rpy_deg: [0.0, 0.0, 131.24]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1904, 0.3285, 0.0]
  rpy_deg: [0.0, 0.0, 174.93]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.271, 0.0822, 0.0]
  rpy_deg: [0.0, 0.0, -40.51]
  scale: 1.1
- class: wood_block
  xyz: [0.3266, 0.2895, 0.0]
  rpy_deg: [0.0, 0.0, -116.22]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2637, 0.0504, 0.0]
  rpy_deg: [0.0, 0.01, -33.55]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1061, 0.3031, 0.0]
  rpy_deg: [0.0, 0.0, 153.88]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1696, 0.0618, 0.0]
  rpy_deg: [0.0, 0.0, 43.83]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0292, 0.0903, 0.0]
  rpy_deg: [0.0, 0.0, 21.84]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0172, 0.1798, 0.0]
  rpy_deg: [0.0, 0.0, 35.0]
  scale: 0.9
- class: sugar_box
  xyz: [0.0659, 0.1965, 0.0]
  rpy_deg: [0.0, 0.0, 136.86]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.132, 0.3115, 0.0]
  rpy_deg: [0.0, 0.0, 54.57]
  scale: 1.0
- class: wood_block
  xyz: [-0.2115, 0.1491, 0.0]
  rpy_deg: [0.0, 0.0, -47.48]
  scale: 0.9
- class: pudding_box
  xyz: [0.1794, 0.0762, 0.0]
  rpy_deg: [0.0, 0.0, 118.94]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2758, 0.3198, 0.0]
  rpy_deg: [0.0, -0.01, 34.1]
  scale: 1.0
- class: sugar_box
  xyz: [0.1844, 0.2809, 0.0]
  rpy_deg: [0.0, 0.01, -34.22]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2896, 0.1791, 0.0]
  rpy_deg: [0.0, 0.0, 138.62]
  scale: 1.0
- class: pudding_box
  xyz: [0.3456, 0.0817, 0.0]
  rpy_deg: [0.0, 0.0, 150.38]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2622, 0.3298, 0.0]
  rpy_deg: [0.0, 0.0, 157.9]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0756, 0.0483, 0.0]
  rpy_deg: [0.0, 0.0, 77.69]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0904, 0.0666, 0.0]
  rpy_deg: [0.0, 0.0, -169.46]
  scale: 0.9
