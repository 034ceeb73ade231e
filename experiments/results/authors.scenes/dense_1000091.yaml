format: msdm-scene/1
name: dense_1000091
objects:
- class: pudding_box
  xyz: [0.2371, 0.1591, 0.0]
  rpy_deg: [0.0, 0.0, 90.14]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1424, 0.1025, 0.0]
  rpy_deg: [0.0, -0.01, 148.54]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0211, 0.257, 0.0]
  rpy_deg: [0.0, 0.0, -119.88]
  scale: 0.9
- class: wood_block
  xyz: [-0.1944, 0.3004, 0.0]
  rpy_deg: [0.0, 0.0, -132.8]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3509, 0.1757, 0.0]
  rpy_deg: [0.0, 0.0, 39.02]
  scale: 0.9
- class: sugar_box
  xyz: [0.3071, 0.0582, 0.0]
  rpy_deg: [0.0, 0.0, 40.35]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2625, 0.249, 0.0]
  rpy_deg: [0.0, 0.0, -97.87]
  scale: 1.0
- class: sugar_box
  xyz: [0.3424, 0.1505, 0.0]
  rpy_deg: [0.0, 0.0, 89.23]
  scale: 0.9
- class: pudding_box
  xyz: [0.1322, 0.2328, 0.0]
  rpy_deg: [0.0, 0.0, -151.81]
  scale: 1.0
- class: sugar_box
  xyz: [0.0365, 0.0673, 0.0]
  rpy_deg: [0.0, 0.0, -86.77]
  scale: 0.9
- class: mug
  xyz: [-0.2609, 0.2435, 0.0]
  rpy_deg: [0.0, 0.0, 125.08]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0608, 0.133, 0.0]
  rpy_deg: [0.0, 0.0, -101.07]
  scale: 1.0
- class: wood_block
  xyz: [-0.2389, 0.0867, 0.0]
  rpy_deg: [0.0, 0.0, -130.12]
  scale: 1.0
- class: mug
  xyz: [0.1448, 0.087, 0.0]
  rpy_deg: [0.0, 0.0, 176.99]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0813, 0.0882, 0.0]
  rpy_deg: [0.0, 0.0, 106.62]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.134, 0.2059, 0.0]
  rpy_deg: [0.0, 0.0, 94.42]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2949, 0.3387, 0.0]
  rpy_deg: [0.0, 0.0, 176.08]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0782, 0.3478, 0.0]
  rpy_deg: [0.0, 0.0, 100.96]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0798, 0.3326, 0.0]
  rpy_deg: [0.0, 0.0, -29.25]
  scale: 1.0
- class: sugar_box
  xyz: [0.0639, 0.2182, 0.0]
  rpy_deg: [0.0, 0.0, -142.32]
  scale: 0.9
- class: pudding_box
  xyz: [0.1922, 0.3224, 0.0]
  rpy_deg: [0.0, 0.0, -19.97]
  scale: 1.0
- class: chips_can
  xyz: [-0.0486, 0.0443, 0.0]
  rpy_deg: [0.0, 0.0, -54.06]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3554, 0.0704, 0.0]
  rpy_deg: [0.0, 0.0, 23.39]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3522, 0.32, 0.0]
  rpy_deg: [0.0, 0.0, 125.9]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2272, 0.199, 0.0]
  rpy_deg: [0.0, 0.0, 116.38]
  scale: 1.0
