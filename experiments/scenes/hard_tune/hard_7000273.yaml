format: msdm-scene/1
name: hard_7000273
objects:
- class: wood_block
  xyz: [0.2342, 0.0633, 0.0]
  rpy_deg: [0.0, 0.0, -140.18]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2725, 0.3085, 0.0]
  rpy_deg: [0.0, 0.0, 8.46]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.319, 0.1052, 0.0]
  rpy_deg: [0.0, 0.0, 13.45]
  scale: 0.9
- class: mug
  xyz: [0.2767, 0.2854, 0.0]
  rpy_deg: [0.0, 0.0, 128.55]
  scale: 0.9
- class: wood_block
  xyz: [0.0788, 0.0819, 0.0]
  rpy_deg: [0.0, 0.0, 91.49]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0218, 0.2637, 0.0]
  rpy_deg: [0.0, 0.0, 24.91]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2466, 0.0864, 0.0]
  rpy_deg: [0.0, 0.0, 136.78]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1405, 0.2854, 0.0]
  rpy_deg: [0.0, 0.0, 34.19]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.2261, 0.2337, 0.0]
  rpy_deg: [0.0, 0.0, -26.34]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2023, 0.2315, 0.0]
  rpy_deg: [0.0, 0.0, 60.01]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1292, 0.3083, 0.0]
  rpy_deg: [0.0, 0.0, 151.28]
  scale: 1.0
- class: chips_can
  xyz: [-0.0538, 0.1103, 0.0]
  rpy_deg: [0.0, 0.0, -53.44]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1937, 0.1439, 0.0]
  rpy_deg: [0.0, 0.0, -53.39]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0477, 0.3627, 0.0]
  rpy_deg: [0.0, 0.0, -88.69]
  scale: 1.1
- class: wood_block
  xyz: [-0.1462, 0.0651, 0.0]
  rpy_deg: [0.0, 0.0, -35.58]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1306, 0.1663, 0.0]
  rpy_deg: [0.0, -0.01, -73.95]
  scale: 1.0
- class: chips_can
  xyz: [-0.3489, 0.0925, 0.0]
  rpy_deg: [0.0, 0.0, 104.89]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2989, 0.1594, 0.0]
  rpy_deg: [0.0, 0.0, 76.88]
  scale: 1.1
- class: mug
  xyz: [-0.3511, 0.3395, 0.0]
  rpy_deg: [0.0, 0.0, -82.45]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.35, 0.3478, 0.0]
  rpy_deg: [0.0, 0.0, -126.2]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3702, 0.2466, 0.0]
  rpy_deg: [0.0, 0.0, 166.48]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3339, 0.2545, 0.0]
  rpy_deg: [0.0, 0.0, -14.25]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0631, 0.2432, 0.0]
  rpy_deg: [0.0, 0.0, 46.26]
  scale: 1.1
- class: pudding_box
  xyz: [0.2259, 0.3489, 0.0]
  rpy_deg: [0.0, 0.0, -62.76]
  scale: 1.0
- class: mug
  xyz: [-0.2134, 0.3553, 0.0]
  rpy_deg: [0.0, 0.0, -117.89]
  scale: 0.9
