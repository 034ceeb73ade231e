format: msdm-scene/1
name: dense_1000009
objects:
- class: gelatin_box
  xyz: [-0.1006, 0.1022, 0.0]
  rpy_deg: [0.0, 0.0, 156.48]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2162, 0.3307, 0.0]
  rpy_deg: [0.0, 0.0, 42.72]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0724, 0.0983, 0.0]
  rpy_deg: [0.0, 0.0, 7.03]
  scale: 1.1
- class: pudding_box
  xyz: [0.0046, 0.1982, 0.0]
  rpy_deg: [0.0, 0.0, -4.19]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0726, 0.175, 0.0]
  rpy_deg: [0.0, 0.0, 79.13]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2501, 0.3208, 0.0]
  rpy_deg: [0.0, 0.0, -72.32]
  scale: 1.0
- class: pudding_box
  xyz: [0.341, 0.2462, 0.0]
  rpy_deg: [0.0, 0.0, 69.24]
  scale: 0.9
- class: mug
  xyz: [0.2746, 0.2036, 0.0]
  rpy_deg: [0.0, 0.0, -15.42]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.012, 0.289, 0.0]
  rpy_deg: [0.0, 0.0, -93.89]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2319, 0.0962, 0.0]
  rpy_deg: [0.0, 0.0, -37.25]
  scale: 1.1
- class: chips_can
  xyz: [-0.1843, 0.1678, 0.0]
  rpy_deg: [0.0, 0.0, -139.2]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.3166, 0.1295, 0.0]
  rpy_deg: [0.0, 0.0, -20.89]
  scale: 1.1
- class: chips_can
  xyz: [0.1194, 0.2927, 0.0]
  rpy_deg: [0.0, 0.0, -91.8]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1219, 0.2735, 0.0]
  rpy_deg: [0.0, 0.0, -125.13]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3378, 0.1142, 0.0]
  rpy_deg: [0.0, 0.0, -137.76]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.183, 0.0533, 0.0]
  rpy_deg: [0.0, 0.0, 48.92]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1331, 0.1728, 0.0]
  rpy_deg: [0.0, 0.0, 144.12]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3259, 0.2562, 0.0]
  rpy_deg: [0.0, 0.0, 41.32]
  scale: 1.0
- class: pudding_box
  xyz: [0.0305, 0.3643, 0.0]
  rpy_deg: [0.0, 0.0, -93.48]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1074, 0.3409, 0.0]
  rpy_deg: [0.0, 0.0, -130.52]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.314, 0.3589, 0.0]
  rpy_deg: [0.0, 0.01, -124.21]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0333, 0.103, 0.0]
  rpy_deg: [0.0, 0.0, -173.97]
  scale: 0.9
- class: sugar_box
  xyz: [0.3207, 0.0282, 0.0]
  rpy_deg: [0.0, -0.01, 95.13]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3401, 0.3385, 0.0]
  rpy_deg: [0.0, 0.0, -176.49]
  scale: 0.9
- class: sugar_box
  xyz: [0.1439, 0.0492, 0.0]
  rpy_deg: [0.0, 0.0, -119.18]
  scale: 0.9
