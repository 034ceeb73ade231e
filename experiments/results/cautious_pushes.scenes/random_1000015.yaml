format: msdm-scene/1
name: random_1000015
objects:
- class: pudding_box
  xyz: [0.0565, 0.2764, 0.0]
  rpy_deg: [-0.01, 0.0, 19.79]
  scale: 1.0
- class: cracker_box
  xyz: [0.2843, 0.1558, 0.0]
  rpy_deg: [0.0, 0.0, 161.23]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2113, 0.3131, 0.0]
  rpy_deg: [0.0, 0.0, 120.83]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.0389, 0.3361, 0.0]
  rpy_deg: [0.0, 0.0, 76.98]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0614, 0.1047, 0.0]
  rpy_deg: [0.0, 0.0, 164.22]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2687, 0.0993, 0.0456]
  rpy_deg: [90.03, -2.7, 76.19]
  scale: 0.9
- class: mug
  xyz: [0.169, 0.1721, 0.0]
  rpy_deg: [0.0, 0.0, -130.09]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3534, 0.3358, 0.0]
  rpy_deg: [0.0, 0.0, -178.85]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2692, 0.3383, 0.0]
  rpy_deg: [0.0, 0.0, -86.21]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0384, 0.1368, 0.0]
  rpy_deg: [0.0, 0.0, 72.55]
  scale: 0.9
- class: mug
  xyz: [-0.1283, 0.27, 0.0]
  rpy_deg: [0.0, 0.0, -175.31]
  scale: 0.9
- class: cracker_box
  xyz: [-0.3292, 0.1069, 0.0]
  rpy_deg: [0.0, 0.0, 141.55]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2111, 0.2576, 0.0]
  rpy_deg: [0.0, 0.0, -106.6]
  scale: 1.0
