format: msdm-scene/1
name: dense_1000007
objects:
- class: wood_block
  xyz: [-0.1178, 0.0694, 0.0]
  rpy_deg: [0.0, 0.0, -22.0]
  scale: 0.9
- class: chips_can
  xyz: [0.0741, 0.163, 0.0]
  rpy_deg: [0.0, 0.0, -175.24]
  scale: 0.9
- class: wood_block
  xyz: [-0.2356, 0.2872, 0.0]
  rpy_deg: [0.0, 0.0, -25.51]
  scale: 1.1
- class: cracker_box
  xyz: [0.2215, 0.1901, 0.0]
  rpy_deg: [0.0, 0.0, -15.73]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0172, 0.0607, 0.0]
  rpy_deg: [0.0, 0.0, -28.95]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0736, 0.3454, 0.0]
  rpy_deg: [0.0, 0.0, 29.29]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1114, 0.0593, 0.0]
  rpy_deg: [0.0, 0.0, -168.43]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3085, 0.1042, 0.0]
  rpy_deg: [0.0, 0.0, 170.26]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0181, 0.2221, 0.0]
  rpy_deg: [0.0, 0.01, 96.89]
  scale: 1.1
- class: cracker_box
  xyz: [-0.252, 0.148, 0.0]
  rpy_deg: [0.0, 0.0, 154.87]
  scale: 0.9
- class: mug
  xyz: [0.2642, 0.3391, 0.0]
  rpy_deg: [0.0, 0.0, -155.53]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0384, 0.3286, 0.0]
  rpy_deg: [0.0, 0.0, 122.02]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.3333, 0.2213, 0.0]
  rpy_deg: [0.0, 0.0, 33.3]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0905, 0.1584, 0.0]
  rpy_deg: [0.0, 0.0, -166.29]
  scale: 1.1
- class: pudding_box
  xyz: [-0.207, 0.0759, 0.0]
  rpy_deg: [0.0, 0.0, -2.8]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1449, 0.2905, 0.0]
  rpy_deg: [0.0, 0.0, -154.08]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3298, 0.2352, 0.0]
  rpy_deg: [0.0, 0.0, -101.72]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0493, 0.2641, 0.0]
  rpy_deg: [0.0, 0.01, 112.11]
  scale: 1.0
- class: chips_can
  xyz: [0.2113, 0.0466, 0.0]
  rpy_deg: [0.0, 0.0, -11.21]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1502, 0.2346, 0.0]
  rpy_deg: [0.0, 0.0, -107.52]
  scale: 0.9
- class: gelatin_box
  xyz: [0.346, 0.3262, 0.0]
  rpy_deg: [0.0, 0.0, -148.75]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.3194, 0.0656, 0.0]
  rpy_deg: [0.0, 0.0, 48.76]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3274, 0.3349, 0.0]
  rpy_deg: [0.0, 0.0, -136.4]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1235, 0.3151, 0.0]
  rpy_deg: [0.0, 0.0, 158.13]
  scale: 0.9
