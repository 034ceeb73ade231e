format: msdm-scene/1
name: hard_6000187
objects:
- class: wood_block
  xyz: [-0.1993, 0.0776, 0.0]
  rpy_deg: [0.0, 0.0, -161.67]
  scale: 1.1
- class: cracker_box
  xyz: [0.271, 0.0744, 0.0]
  rpy_deg: [0.0, 0.0, 127.39]
  scale: 0.9
- class: wood_block
  xyz: [0.1085, 0.1471, 0.0]
  rpy_deg: [0.0, 0.0, 174.22]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0423, 0.0682, 0.0]
  rpy_deg: [0.0, 0.0, 160.38]
  scale: 1.1
- class: pudding_box
  xyz: [0.2441, 0.3164, 0.0]
  rpy_deg: [0.0, 0.0, 60.76]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1131, 0.2303, 0.0]
  rpy_deg: [0.0, 0.0, -83.33]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2369, 0.158, 0.0]
  rpy_deg: [0.0, 0.0, 97.04]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3247, 0.1097, 0.0]
  rpy_deg: [0.0, 0.0, -121.18]
  scale: 1.1
- class: mug
  xyz: [-0.3444, 0.2772, 0.0]
  rpy_deg: [0.0, 0.0, 113.06]
  scale: 1.1
- class: sugar_box
  xyz: [0.0924, 0.0348, 0.0]
  rpy_deg: [0.0, 0.0, -73.81]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.219, 0.289, 0.0]
  rpy_deg: [0.0, 0.0, 105.34]
  scale: 1.1
- class: mug
  xyz: [-0.0062, 0.2751, 0.0]
  rpy_deg: [0.0, 0.0, -6.26]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0528, 0.1595, 0.0]
  rpy_deg: [0.0, 0.0, -114.79]
  scale: 1.1
- class: mug
  xyz: [-0.0679, 0.3475, 0.0]
  rpy_deg: [0.0, 0.0, 13.74]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1256, 0.3309, 0.0]
  rpy_deg: [0.0, 0.0, 112.15]
  scale: 0.9
- class: pudding_box
  xyz: [0.308, 0.2587, 0.0]
  rpy_deg: [0.0, 0.0, 137.47]
  scale: 1.1
- class: wood_block
  xyz: [0.1966, 0.1257, 0.0]
  rpy_deg: [0.0, 0.0, -7.51]
  scale: 0.9
- class: gelatin_box
  xyz: [0.183, 0.2561, 0.0]
  rpy_deg: [0.0, 0.0, -21.01]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1048, 0.251, 0.0]
  rpy_deg: [0.0, 0.0, -160.0]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.3105, 0.3519, 0.0]
  rpy_deg: [0.0, 0.0, -169.83]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2598, 0.3562, 0.0]
  rpy_deg: [0.0, 0.0, -18.39]
  scale: 1.0
- class: sugar_box
  xyz: [0.0381, 0.0696, 0.0]
  rpy_deg: [0.0, 0.0, -39.34]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0363, 0.3468, 0.0]
  rpy_deg: [0.0, 0.0, 54.22]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1413, 0.3429, 0.0]
  rpy_deg: [0.0, 0.0, -149.43]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1371, 0.1459, 0.0]
  rpy_deg: [0.0, 0.0, -117.35]
  scale: 1.0
