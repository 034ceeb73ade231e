format: msdm-scene/1
name: hard_7000146
objects:
- class: tomato_soup_can
  xyz: [-0.2193, 0.2682, 0.0]
  rpy_deg: [0.0, 0.0, 129.6]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0574, 0.0693, 0.0]
  rpy_deg: [0.0, 0.0, -154.5]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0001, 0.2485, 0.0]
  rpy_deg: [0.0, 0.0, -24.78]
  scale: 0.9
- class: pudding_box
  xyz: [0.3176, 0.249, 0.0]
  rpy_deg: [0.0, 0.0, -64.0]
  scale: 1.1
- class: cracker_box
  xyz: [0.1732, 0.1046, 0.0]
  rpy_deg: [0.0, 0.0, -134.06]
  scale: 1.0
- class: chips_can
  xyz: [-0.0797, 0.148, 0.0]
  rpy_deg: [0.0, 0.0, 52.61]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.3323, 0.0946, 0.0]
  rpy_deg: [0.0, 0.0, 150.96]
  scale: 1.0
- class: pudding_box
  xyz: [-0.063, 0.3234, 0.0]
  rpy_deg: [0.0, 0.0, -88.96]
  scale: 1.0
- class: cracker_box
  xyz: [-0.339, 0.1075, 0.0]
  rpy_deg: [0.0, 0.0, -168.15]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1807, 0.0796, 0.0]
  rpy_deg: [0.0, 0.0, -138.29]
  scale: 0.9
- class: chips_can
  xyz: [-0.2323, 0.1557, 0.0]
  rpy_deg: [0.0, 0.0, 66.01]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0655, 0.0564, 0.0]
  rpy_deg: [0.0, 0.0, -25.98]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.303, 0.285, 0.0]
  rpy_deg: [0.0, 0.0, 131.29]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0834, 0.3241, 0.0]
  rpy_deg: [0.0, 0.0, -169.14]
  scale: 1.0
- class: mug
  xyz: [0.2469, 0.3199, 0.0]
  rpy_deg: [0.0, 0.0, -10.16]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1919, 0.3483, 0.0]
  rpy_deg: [0.0, 0.0, 10.71]
  scale: 1.0
- class: sugar_box
  xyz: [0.2531, 0.1224, 0.0]
  rpy_deg: [0.0, 0.0, -123.53]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0939, 0.2517, 0.0]
  rpy_deg: [0.0, 0.0, 4.3]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1872, 0.23, 0.0]
  rpy_deg: [0.0, 0.0, -92.01]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1545, 0.3493, 0.0]
  rpy_deg: [0.0, 0.0, -63.13]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.046, 0.2329, 0.0]
  rpy_deg: [0.0, 0.0, 7.87]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3383, 0.3287, 0.0]
  rpy_deg: [0.0, 0.0, 105.68]
  scale: 0.9
- class: sugar_box
  xyz: [0.0382, 0.1769, 0.0]
  rpy_deg: [0.0, 0.01, -88.54]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2614, 0.3542, 0.0]
  rpy_deg: [0.0, 0.0, 82.36]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.102, 0.3653, 0.0]
  rpy_deg: [0.0, 0.0, 107.9]
  scale: 0.9
