format: msdm-scene/1
name: random_1000013
objects:
- class: mustard_bottle
  xyz: [0.2255, 0.1064, 0.0]
  rpy_deg: [0.0, 0.0, 39.89]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2895, 0.1084, 0.0]
  rpy_deg: [0.0, 0.0, 138.55]
  scale: 0.9
- class: chips_can
  xyz: [0.1688, 0.2822, 0.0]
  rpy_deg: [0.0, 0.0, 90.68]
  scale: 1.1
- class: wood_block
  xyz: [0.0712, 0.3523, 0.0]
  rpy_deg: [0.0, 0.0, 1.18]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1275, 0.0939, 0.0]
  rpy_deg: [0.0, 0.0, 91.14]
  scale: 1.1
- class: pudding_box
  xyz: [0.0101, 0.1666, 0.0]
  rpy_deg: [0.0, 0.0, -119.29]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2639, 0.2612, 0.0]
  rpy_deg: [0.0, 0.0, 15.48]
  scale: 0.9
- class: chips_can
  xyz: [0.1211, 0.1522, 0.0]
  rpy_deg: [0.0, 0.0, 115.03]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0144, 0.2442, 0.0]
  rpy_deg: [0.0, 0.0, 102.12]
  scale: 1.0
- class: mug
  xyz: [0.2788, 0.3314, 0.0]
  rpy_deg: [0.0, 0.0, -91.7]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0571, 0.0484, 0.0]
  rpy_deg: [0.0, 0.0, 118.63]
  scale: 0.9
