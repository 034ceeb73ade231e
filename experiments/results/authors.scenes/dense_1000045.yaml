format: msdm-scene/1
name: dense_1000045
objects:
- class: potted_meat_can
  xyz: [0.3318, 0.2841, 0.0]
  rpy_deg: [0.0, 0.0, 52.34]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3172, 0.0862, 0.0]
  rpy_deg: [0.0, 0.0, -115.93]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2637, 0.206, 0.0]
  rpy_deg: [0.0, 0.0, 135.23]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.121, 0.2728, 0.0]
  rpy_deg: [0.0, 0.0, 25.67]
  scale: 1.0
- class: cracker_box
  xyz: [0.2668, 0.1733, 0.0]
  rpy_deg: [0.0, 0.0, 66.98]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2017, 0.111, 0.0]
  rpy_deg: [0.0, 0.0, -32.57]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2183, 0.3287, 0.0]
  rpy_deg: [0.0, 0.01, 63.06]
  scale: 1.0
- class: sugar_box
  xyz: [0.042, 0.0466, 0.0]
  rpy_deg: [0.0, 0.0, 98.79]
  scale: 0.9
- class: chips_can
  xyz: [0.1337, 0.2921, 0.0]
  rpy_deg: [0.0, 0.0, 20.82]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0716, 0.1237, 0.0]
  rpy_deg: [0.0, 0.0, 134.83]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3339, 0.0751, 0.0]
  rpy_deg: [0.0, 0.0, -104.93]
  scale: 0.9
- class: sugar_box
  xyz: [0.0673, 0.2408, 0.0]
  rpy_deg: [0.0, 0.0, 33.64]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0073, 0.3331, 0.0]
  rpy_deg: [0.0, 0.0, 67.77]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0226, 0.1246, 0.0]
  rpy_deg: [0.0, 0.0, 124.91]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0489, 0.2302, 0.0]
  rpy_deg: [0.0, 0.0, -33.18]
  scale: 1.1
- class: chips_can
  xyz: [-0.121, 0.3527, 0.0]
  rpy_deg: [0.0, 0.0, -25.89]
  scale: 1.1
- class: cracker_box
  xyz: [-0.3483, 0.3009, 0.0]
  rpy_deg: [0.0, 0.0, -172.44]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1827, 0.0826, 0.0]
  rpy_deg: [0.0, 0.0, 97.4]
  scale: 1.0
- class: sugar_box
  xyz: [0.2341, 0.2854, 0.0]
  rpy_deg: [0.0, 0.0, 39.56]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1417, 0.1958, 0.0]
  rpy_deg: [0.0, 0.0, -89.07]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1193, 0.1742, 0.0]
  rpy_deg: [0.0, 0.0, 53.3]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2912, 0.3453, 0.0]
  rpy_deg: [0.0, 0.0, -10.33]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3227, 0.1436, 0.0]
  rpy_deg: [0.0, 0.0, 67.33]
  scale: 1.0
- class: sugar_box
  xyz: [0.2004, 0.3603, 0.0]
  rpy_deg: [0.0, 0.0, -97.25]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0846, 0.0444, 0.0]
  rpy_deg: [0.0, 0.0, 96.23]
  scale: 0.9
