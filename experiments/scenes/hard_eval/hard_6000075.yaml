format: msdm-scene/1
name: hard_6000075
objects:
- class: wood_block
  xyz: [0.1554, 0.0802, 0.0]
  rpy_deg: [0.0, 0.0, 35.74]
  scale: 1.1
- class: cracker_box
  xyz: [0.0222, 0.0574, 0.0]
  rpy_deg: [0.0, 0.0, -97.47]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2197, 0.1469, 0.0]
  rpy_deg: [0.0, 0.0, -18.28]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1064, 0.0878, 0.0]
  rpy_deg: [0.0, 0.0, 147.74]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1421, 0.2695, 0.0]
  rpy_deg: [0.0, 0.0, -158.31]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3346, 0.0603, 0.0]
  rpy_deg: [0.0, 0.0, -1.02]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2994, 0.0626, 0.0]
  rpy_deg: [0.0, 0.0, 77.66]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3205, 0.2815, 0.0]
  rpy_deg: [0.0, 0.0, 81.08]
  scale: 1.1
- class: wood_block
  xyz: [0.2604, 0.1299, 0.0]
  rpy_deg: [0.0, 0.0, -157.25]
  scale: 0.9
- class: chips_can
  xyz: [-0.3122, 0.1601, 0.0]
  rpy_deg: [0.0, 0.0, -107.05]
  scale: 1.0
- class: pudding_box
  xyz: [0.3659, 0.3194, 0.0]
  rpy_deg: [0.0, 0.0, 172.89]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.0903, 0.2851, 0.0]
  rpy_deg: [0.0, 0.01, 84.45]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3044, 0.2722, 0.0]
  rpy_deg: [0.0, 0.0, -41.52]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1695, 0.0657, 0.0]
  rpy_deg: [0.0, 0.0, -177.9]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0108, 0.1419, 0.0]
  rpy_deg: [0.0, 0.0, -115.66]
  scale: 1.1
- class: chips_can
  xyz: [0.3428, 0.1523, 0.0]
  rpy_deg: [0.0, 0.0, -166.77]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2216, 0.321, 0.0]
  rpy_deg: [0.0, 0.0, -1.37]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1394, 0.3611, 0.0]
  rpy_deg: [0.0, 0.0, 91.64]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1045, 0.1676, 0.0]
  rpy_deg: [0.0, 0.0, -95.44]
  scale: 0.9
- class: pudding_box
  xyz: [0.0755, 0.2669, 0.0]
  rpy_deg: [0.0, 0.0, -166.63]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2359, 0.2385, 0.0]
  rpy_deg: [0.0, 0.0, 12.48]
  scale: 1.1
- class: sugar_box
  xyz: [0.1603, 0.1748, 0.0]
  rpy_deg: [0.0, 0.0, -97.69]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1909, 0.3572, 0.0]
  rpy_deg: [0.0, 0.0, -139.58]
  scale: 1.0
- class: pudding_box
  xyz: [0.0133, 0.3314, 0.0]
  rpy_deg: [0.0, 0.0, -17.96]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0563, 0.3536, 0.0]
  rpy_deg: [0.0, 0.0, -57.55]
  scale: 1.1
