format: msdm-scene/1
name: dense_1000035
objects:
- class: bleach_cleanser
  xyz: [-0.0228, 0.33, 0.0]
  rpy_deg: [0.0, 0.0, 108.59]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2428, 0.1782, 0.0]
  rpy_deg: [0.0, 0.0, -16.91]
  scale: 1.1
- class: wood_block
  xyz: [0.3319, 0.2015, 0.0]
  rpy_deg: [0.0, 0.0, 23.31]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0946, 0.1744, 0.0]
  rpy_deg: [0.0, 0.0, -69.01]
  scale: 1.0
- class: master_chef_can
  xyz: [0.1734, 0.1234, 0.0]
  rpy_deg: [0.0, 0.0, -136.79]
  scale: 1.1
- class: sugar_box
  xyz: [0.2541, 0.1008, 0.0]
  rpy_deg: [0.0, 0.0, -15.92]
  scale: 1.0
- class: cracker_box
  xyz: [-0.3217, 0.2012, 0.0]
  rpy_deg: [0.0, 0.0, -28.58]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0114, 0.21, 0.0]
  rpy_deg: [0.0, 0.0, 23.43]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0398, 0.0626, 0.0]
  rpy_deg: [0.0, 0.0, 4.03]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.272, 0.3468, 0.0]
  rpy_deg: [0.0, 0.0, 44.14]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3329, 0.103, 0.0]
  rpy_deg: [0.0, 0.0, 152.79]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1342, 0.2912, 0.0]
  rpy_deg: [0.0, 0.0, -98.35]
  scale: 1.1
- class: mug
  xyz: [0.2402, 0.2965, 0.0]
  rpy_deg: [0.0, 0.0, -83.29]
  scale: 1.1
- class: wood_block
  xyz: [-0.1773, 0.0733, 0.0]
  rpy_deg: [0.0, 0.0, -104.09]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1236, 0.3131, 0.0]
  rpy_deg: [0.0, 0.0, -121.21]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0477, 0.0931, 0.0]
  rpy_deg: [0.0, 0.0, -122.18]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2264, 0.2855, 0.0]
  rpy_deg: [0.0, 0.0, -80.96]
  scale: 1.0
- class: mug
  xyz: [0.104, 0.2106, 0.0]
  rpy_deg: [0.0, 0.0, -138.36]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3343, 0.2962, 0.0]
  rpy_deg: [0.0, 0.0, 21.08]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3137, 0.3617, 0.0]
  rpy_deg: [0.0, 0.0, -59.27]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2846, 0.081, 0.0]
  rpy_deg: [0.0, 0.0, -18.62]
  scale: 0.9
- class: sugar_box
  xyz: [0.0868, 0.3529, 0.0]
  rpy_deg: [0.0, 0.0, 105.37]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3619, 0.3152, 0.0]
  rpy_deg: [0.0, 0.0, 158.72]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3517, 0.0757, 0.0]
  rpy_deg: [0.01, 0.0, -156.28]
  scale: 1.0
