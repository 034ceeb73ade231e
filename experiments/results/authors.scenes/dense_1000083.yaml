format: msdm-scene/1
name: dense_1000083
objects:
- class: cracker_box
  xyz: [-0.0004, 0.0898, 0.0]
  rpy_deg: [0.0, 0.0, -32.99]
  scale: 0.9
- class: wood_block
  xyz: [-0.2263, 0.241, 0.0]
  rpy_deg: [0.0, 0.0, 59.25]
  scale: 1.0
- class: wood_block
  xyz: [0.1901, 0.1846, 0.0]
  rpy_deg: [0.0, 0.0, 11.2]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2726, 0.0914, 0.0]
  rpy_deg: [0.0, 0.0, -172.55]
  scale: 0.9
- class: chips_can
  xyz: [-0.0725, 0.2125, 0.0]
  rpy_deg: [0.0, 0.0, -83.68]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2048, 0.2808, 0.0]
  rpy_deg: [0.0, 0.0, 115.03]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0985, 0.1121, 0.0]
  rpy_deg: [0.0, 0.0, 171.26]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0837, 0.2571, 0.0]
  rpy_deg: [0.0, 0.0, 33.21]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3255, 0.2857, 0.0]
  rpy_deg: [0.0, 0.0, -41.21]
  scale: 0.9
- class: pudding_box
  xyz: [0.2822, 0.1821, 0.0]
  rpy_deg: [0.0, 0.0, -150.79]
  scale: 1.1
- class: chips_can
  xyz: [0.0013, 0.355, 0.0]
  rpy_deg: [0.0, 0.0, -62.96]
  scale: 0.9
- class: cracker_box
  xyz: [-0.3493, 0.1926, 0.0]
  rpy_deg: [0.0, 0.0, -2.41]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1681, 0.1803, 0.0]
  rpy_deg: [0.0, 0.0, 163.57]
  scale: 1.0
- class: cracker_box
  xyz: [0.2428, 0.0625, 0.0]
  rpy_deg: [0.0, 0.0, -105.3]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1522, 0.3315, 0.0]
  rpy_deg: [0.0, 0.0, -42.75]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1656, 0.3448, 0.0]
  rpy_deg: [0.0, 0.0, -53.3]
  scale: 1.0
- class: pudding_box
  xyz: [-0.237, 0.3318, 0.0]
  rpy_deg: [0.0, 0.0, 133.46]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1852, 0.0607, 0.0]
  rpy_deg: [0.0, 0.0, 109.6]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0776, 0.3097, 0.0]
  rpy_deg: [0.0, 0.0, 153.44]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1006, 0.0877, 0.0]
  rpy_deg: [0.0, 0.0, 1.42]
  scale: 1.0
