format: msdm-scene/1
name: hard_6000109
objects:
- class: sugar_box
  xyz: [0.0861, 0.0781, 0.0]
  rpy_deg: [0.0, 0.0, 161.53]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2418, 0.3299, 0.0]
  rpy_deg: [0.0, 0.0, 59.67]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1952, 0.0982, 0.0]
  rpy_deg: [0.0, 0.0, -90.24]
  scale: 1.1
- class: cracker_box
  xyz: [0.3126, 0.1216, 0.0]
  rpy_deg: [0.0, 0.0, -141.29]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1881, 0.1375, 0.0]
  rpy_deg: [0.0, 0.0, -0.63]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0663, 0.3536, 0.0]
  rpy_deg: [0.0, 0.0, 46.83]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1369, 0.2509, 0.0]
  rpy_deg: [0.0, 0.0, 86.52]
  scale: 1.0
- class: wood_block
  xyz: [-0.3067, 0.0776, 0.0]
  rpy_deg: [0.0, 0.0, 59.46]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2391, 0.2902, 0.0]
  rpy_deg: [0.0, 0.0, -96.68]
  scale: 1.0
- class: chips_can
  xyz: [-0.1118, 0.0462, 0.0]
  rpy_deg: [0.0, 0.0, -25.62]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0688, 0.2623, 0.0]
  rpy_deg: [0.0, 0.0, 20.32]
  scale: 1.0
- class: pudding_box
  xyz: [0.2679, 0.2775, 0.0]
  rpy_deg: [0.0, 0.0, -47.86]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2103, 0.3544, 0.0]
  rpy_deg: [0.0, 0.0, 82.18]
  scale: 1.1
- class: pudding_box
  xyz: [-0.3175, 0.2704, 0.0]
  rpy_deg: [0.0, 0.0, -140.55]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0121, 0.1375, 0.0]
  rpy_deg: [0.0, 0.0, 50.27]
  scale: 1.1
- class: mug
  xyz: [0.0283, 0.25, 0.0]
  rpy_deg: [0.0, 0.0, -140.43]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0952, 0.3508, 0.0]
  rpy_deg: [0.0, 0.0, -114.18]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.326, 0.2513, 0.0]
  rpy_deg: [0.0, 0.0, -49.57]
  scale: 1.0
- class: chips_can
  xyz: [-0.2717, 0.1571, 0.0]
  rpy_deg: [0.0, 0.0, -179.58]
  scale: 1.0
- class: chips_can
  xyz: [0.2917, 0.0397, 0.0]
  rpy_deg: [0.0, 0.0, -50.11]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0061, 0.3519, 0.0]
  rpy_deg: [0.0, 0.0, 58.98]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1072, 0.1437, 0.0]
  rpy_deg: [0.0, 0.0, 1.51]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2004, 0.0441, 0.0]
  rpy_deg: [0.0, 0.0, -85.6]
  scale: 1.0
