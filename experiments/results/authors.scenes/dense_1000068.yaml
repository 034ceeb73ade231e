format: msdm-scene/1
name: dense_1000068
objects:
- class: pudding_box
  xyz: [0.1369, 0.3239, 0.0]
  rpy_deg: [0.0, 0.0, 16.05]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3182, 0.2693, 0.0]
  rpy_deg: [0.0, 0.0, 74.75]
  scale: 1.0
- class: pudding_box
  xyz: [0.1432, 0.2168, 0.0]
  rpy_deg: [0.0, 0.0, -86.51]
  scale: 1.1
- class: mug
  xyz: [-0.2966, 0.1429, 0.0]
  rpy_deg: [0.0, 0.0, -130.99]
  scale: 1.0
- class: sugar_box
  xyz: [0.1974, 0.0768, 0.0]
  rpy_deg: [0.0, 0.0, -160.29]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0707, 0.1951, 0.0]
  rpy_deg: [0.0, 0.0, -28.43]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2267, 0.3457, 0.0]
  rpy_deg: [0.0, -0.01, -88.33]
  scale: 0.9
- class: mug
  xyz: [0.0288, 0.2231, 0.0]
  rpy_deg: [0.0, 0.0, 45.31]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0818, 0.1242, 0.0]
  rpy_deg: [0.0, 0.0, -36.44]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3471, 0.1198, 0.0]
  rpy_deg: [0.0, 0.0, -168.36]
  scale: 1.1
- class: mug
  xyz: [-0.1352, 0.0974, 0.0]
  rpy_deg: [0.0, 0.0, 121.54]
  scale: 1.1
- class: mug
  xyz: [-0.2908, 0.324, 0.0]
  rpy_deg: [0.0, 0.0, -102.01]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1728, 0.2994, 0.0]
  rpy_deg: [0.0, 0.0, -137.5]
  scale: 1.1
- class: wood_block
  xyz: [0.0329, 0.3383, 0.0]
  rpy_deg: [0.0, 0.0, 167.89]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3753, 0.3344, 0.0]
  rpy_deg: [0.0, 0.0, 1.05]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1108, 0.3576, 0.0]
  rpy_deg: [0.0, 0.0, 51.21]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2168, 0.213, 0.0]
  rpy_deg: [0.0, 0.0, -119.78]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2406, 0.0998, 0.0]
  rpy_deg: [0.0, -0.01, -55.78]
  scale: 1.0
- class: master_chef_can
  xyz: [0.1274, 0.0556, 0.0]
  rpy_deg: [0.0, 0.0, 39.85]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2579, 0.1689, 0.0]
  rpy_deg: [0.0, 0.0, -93.95]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0212, 0.0721, 0.0]
  rpy_deg: [0.0, 0.0, -39.94]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3273, 0.0474, 0.0]
  rpy_deg: [0.0, 0.0, -97.12]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2331, 0.0347, 0.0]
  rpy_deg: [0.0, 0.0, 96.39]
  scale: 0.9
- class: gelatin_box
  xyz: [0.331, 0.3496, 0.0]
  rpy_deg: [0.0, 0.0, -71.79]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.344, 0.0571, 0.0]
  rpy_deg: [0.01, -0.01, -95.78]
  scale: 0.9
