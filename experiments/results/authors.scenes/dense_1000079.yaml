format: msdm-scene/1
name: dense_1000079
objects:
- class: windex_bottle
  xyz: [0.0837, 0.1612, 0.0]
  rpy_deg: [0.0, 0.0, -28.42]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0412, 0.3012, 0.0]
  rpy_deg: [0.0, 0.0, -108.23]
  scale: 1.1
- class: sugar_box
  xyz: [-0.285, 0.1013, 0.0]
  rpy_deg: [0.0, 0.0, -41.18]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1688, 0.3123, 0.0]
  rpy_deg: [-0.01, -0.01, -28.94]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2597, 0.1434, 0.0]
  rpy_deg: [0.0, 0.0, 120.82]
  scale: 0.9
- class: master_chef_can
  xyz: [0.291, 0.069, 0.0]
  rpy_deg: [0.0, 0.0, 43.97]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0121, 0.0886, 0.0]
  rpy_deg: [0.0, 0.0, -100.99]
  scale: 0.9
- class: chips_can
  xyz: [-0.0982, 0.1668, 0.0]
  rpy_deg: [0.0, 0.0, 22.74]
  scale: 1.1
- class: chips_can
  xyz: [0.2151, 0.2785, 0.0]
  rpy_deg: [0.0, 0.0, -176.73]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1811, 0.2882, 0.0]
  rpy_deg: [0.0, 0.0, 20.44]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1343, 0.0714, 0.0]
  rpy_deg: [0.0, 0.0, 19.06]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2919, 0.2207, 0.0]
  rpy_deg: [0.0, 0.0, 56.38]
  scale: 0.9
- class: mug
  xyz: [0.1751, 0.0781, 0.0]
  rpy_deg: [0.0, 0.0, -55.46]
  scale: 1.1
- class: chips_can
  xyz: [0.1852, 0.2081, 0.0]
  rpy_deg: [0.0, 0.0, 104.7]
  scale: 1.0
- class: pudding_box
  xyz: [-0.024, 0.1816, 0.0]
  rpy_deg: [0.0, 0.0, 4.73]
  scale: 1.0
- class: mug
  xyz: [0.1089, 0.3495, 0.0]
  rpy_deg: [0.0, 0.0, -120.51]
  scale: 1.0
- class: wood_block
  xyz: [0.3224, 0.2413, 0.0]
  rpy_deg: [0.0, 0.0, -20.49]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3363, 0.1818, 0.0]
  rpy_deg: [0.0, 0.0, -131.04]
  scale: 0.9
- class: chips_can
  xyz: [0.2822, 0.3431, 0.0]
  rpy_deg: [0.0, 0.0, -33.76]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1994, 0.1653, 0.0]
  rpy_deg: [0.0, 0.0, 24.05]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2783, 0.3276, 0.0]
  rpy_deg: [0.0, 0.0, 164.96]
  scale: 1.0
- class: chips_can
  xyz: [0.0498, 0.2613, 0.0]
  rpy_deg: [0.0, 0.0, -156.96]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3506, 0.1243, 0.0]
  rpy_deg: [0.0, 0.0, -131.29]
  scale: 0.9
