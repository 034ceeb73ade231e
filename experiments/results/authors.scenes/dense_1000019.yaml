format: msdm-scene/1
name: dense_1000019
objects:
- class: tomato_soup_can
  xyz: [-0.3318, 0.0418, 0.0]
  rpy_deg: [0.0, 0.0, -67.3]
  scale: 1.1
- class: master_chef_can
  xyz: [0.29, 0.2772, 0.0]
  rpy_deg: [0.0, 0.0, -3.72]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0193, 0.31, 0.0]
  rpy_deg: [0.0, 0.0, 162.43]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3049, 0.1523, 0.0]
  rpy_deg: [0.0, 0.0, 39.71]
  scale: 1.1
- class: chips_can
  xyz: [0.1106, 0.3187, 0.0]
  rpy_deg: [0.0, 0.0, 65.93]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0362, 0.2031, 0.0]
  rpy_deg: [0.0, 0.0, -112.82]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2498, 0.1073, 0.0]
  rpy_deg: [0.0, 0.0, 61.81]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.3032, 0.2773, 0.0]
  rpy_deg: [0.0, 0.0, 44.54]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1287, 0.3295, 0.0]
  rpy_deg: [0.0, 0.0, -37.96]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0028, 0.097, 0.0]
  rpy_deg: [0.0, 0.0, 125.71]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2159, 0.0878, 0.0]
  rpy_deg: [0.0, 0.0, -142.96]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0723, 0.0427, 0.0]
  rpy_deg: [0.0, 0.0, 12.34]
  scale: 1.1
- class: wood_block
  xyz: [0.1229, 0.1922, 0.0]
  rpy_deg: [0.0, 0.0, 141.4]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1334, 0.1186, 0.0]
  rpy_deg: [0.0, 0.0, 172.61]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.106, 0.0667, 0.0]
  rpy_deg: [0.0, 0.0, -28.97]
  scale: 1.0
- class: chips_can
  xyz: [-0.183, 0.223, 0.0]
  rpy_deg: [0.0, 0.0, -176.36]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2037, 0.3298, 0.0]
  rpy_deg: [0.0, 0.0, 156.34]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0912, 0.2958, 0.0]
  rpy_deg: [0.0, 0.0, -49.1]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2002, 0.2676, 0.0]
  rpy_deg: [0.0, 0.0, -92.4]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2339, 0.3578, 0.0]
  rpy_deg: [0.0, 0.0, 100.43]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3538, 0.357, 0.0]
  rpy_deg: [0.0, 0.0, 175.67]
  scale: 1.0
