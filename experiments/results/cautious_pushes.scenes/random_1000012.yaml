format: msdm-scene/1
name: random_1000012
objects:
- class: windex_bottle
  xyz: [-0.072, 0.2379, 0.0]
  rpy_deg: [0.0, 0.0, -36.78]
  scale: 1.1
- class: cracker_box
  xyz: [0.1799, 0.2873, 0.0]
  rpy_deg: [0.0, 0.0, 130.96]
  scale: 0.9
- class: mug
  xyz: [-0.1583, 0.1732, 0.0]
  rpy_deg: [0.0, 0.0, -33.96]
  scale: 0.9
- class: wood_block
  xyz: [-0.1381, 0.3296, 0.0]
  rpy_deg: [0.0, 0.0, -56.66]
  scale: 1.0
- class: mug
  xyz: [0.166, 0.1022, 0.0]
  rpy_deg: [0.0, 0.0, -92.8]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3012, 0.1962, 0.0]
  rpy_deg: [0.0, 0.0, -130.19]
  scale: 0.9
- class: wood_block
  xyz: [-0.0665, 0.0553, 0.0]
  rpy_deg: [0.0, 0.0, 176.13]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2342, 0.0884, 0.0]
  rpy_deg: [0.0, 0.01, -72.83]
  scale: 1.0
- class: pudding_box
  xyz: [-0.261, 0.3263, 0.0]
  rpy_deg: [0.0, -0.01, 89.51]
  scale: 0.9
