format: msdm-scene/1
name: dense_1000090
objects:
- class: windex_bottle
  xyz: [-0.3133, 0.3232, 0.0]
  rpy_deg: [0.0, 0.0, 114.55]
  scale: 1.0
- class: wood_block
  xyz: [0.2731, 0.3235, 0.0]
  rpy_deg: [0.0, 0.0, -11.83]
  scale: 1.0
- class: mug
  xyz: [-0.1735, 0.2331, 0.0]
  rpy_deg: [0.0, 0.0, 162.88]
  scale: 1.1
- class: cracker_box
  xyz: [-0.149, 0.1046, 0.0]
  rpy_deg: [0.0, 0.0, 74.11]
  scale: 0.9
- class: wood_block
  xyz: [0.0158, 0.2909, 0.0]
  rpy_deg: [0.0, 0.0, -104.44]
  scale: 1.0
- class: chips_can
  xyz: [0.0207, 0.1599, 0.0]
  rpy_deg: [0.0, 0.0, 101.85]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2464, 0.1121, 0.0]
  rpy_deg: [0.0, 0.0, -113.91]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1206, 0.244, 0.0]
  rpy_deg: [0.0, 0.0, -99.26]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2224, 0.2294, 0.0]
  rpy_deg: [0.0, 0.0, -112.25]
  scale: 1.1
- class: gelatin_box
  xyz: [0.094, 0.1496, 0.0]
  rpy_deg: [0.0, 0.0, -173.94]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3404, 0.0979, 0.0]
  rpy_deg: [0.0, 0.0, 134.89]
  scale: 0.9
- class: mug
  xyz: [-0.0701, 0.1792, 0.0]
  rpy_deg: [0.0, 0.0, 56.98]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2616, 0.173, 0.0]
  rpy_deg: [0.0, 0.0, 0.97]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0488, 0.0426, 0.0]
  rpy_deg: [0.0, 0.0, 88.6]
  scale: 1.1
- class: sugar_box
  xyz: [0.3233, 0.2219, 0.0]
  rpy_deg: [0.0, 0.0, 21.26]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0945, 0.3408, 0.0]
  rpy_deg: [0.0, 0.0, 106.91]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3454, 0.0581, 0.0]
  rpy_deg: [0.0, 0.0, -52.28]
  scale: 0.9
- class: mug
  xyz: [-0.2611, 0.0605, 0.0]
  rpy_deg: [0.0, 0.0, 65.16]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0192, 0.0821, 0.0]
  rpy_deg: [0.0, 0.0, 75.92]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2156, 0.3395, 0.0]
  rpy_deg: [0.0, 0.0, -179.66]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3428, 0.1954, 0.0]
  rpy_deg: [0.0, 0.0, -40.82]
  scale: 1.0
