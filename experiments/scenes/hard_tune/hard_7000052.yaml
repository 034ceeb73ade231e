format: msdm-scene/1
name: hard_7000052
objects:
- class: windex_bottle
  xyz: [0.2226, 0.0701, 0.0]
  rpy_deg: [0.0, 0.0, -10.11]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3103, 0.3422, 0.0]
  rpy_deg: [0.0, 0.0, -69.18]
  scale: 0.9
- class: chips_can
  xyz: [-0.0995, 0.0998, 0.0]
  rpy_deg: [0.0, 0.0, 145.17]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1167, 0.2931, 0.0]
  rpy_deg: [0.0, 0.0, -51.25]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0586, 0.1101, 0.0]
  rpy_deg: [0.0, 0.0, -96.37]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2084, 0.3444, 0.0]
  rpy_deg: [0.0, 0.0, 22.46]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2058, 0.2982, 0.0]
  rpy_deg: [0.0, 0.0, -44.51]
  scale: 0.9
- class: cracker_box
  xyz: [-0.3124, 0.0847, 0.0]
  rpy_deg: [0.0, 0.0, 141.99]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1741, 0.1674, 0.0]
  rpy_deg: [0.0, 0.0, 111.28]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3356, 0.2826, 0.0]
  rpy_deg: [0.0, 0.0, -11.48]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.209, 0.0672, 0.0]
  rpy_deg: [0.0, 0.0, -69.08]
  scale: 1.1
- class: sugar_box
  xyz: [0.3299, 0.1191, 0.0]
  rpy_deg: [0.0, 0.0, -36.94]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0027, 0.2616, 0.0]
  rpy_deg: [0.0, 0.0, 121.2]
  scale: 1.0
- class: chips_can
  xyz: [0.3599, 0.0463, 0.0]
  rpy_deg: [0.0, 0.0, -66.55]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0844, 0.3512, 0.0]
  rpy_deg: [0.0, 0.0, 76.82]
  scale: 1.0
- class: mug
  xyz: [-0.1334, 0.2729, 0.0]
  rpy_deg: [0.0, 0.0, -153.41]
  scale: 0.9
- class: sugar_box
  xyz: [0.0755, 0.0414, 0.0]
  rpy_deg: [0.0, 0.0, -106.48]
  scale: 1.1
- class: gelatin_box
  xyz: [0.073, 0.3397, 0.0]
  rpy_deg: [0.0, 0.0, 166.81]
  scale: 0.9
- class: mug
  xyz: [0.2308, 0.2463, 0.0]
  rpy_deg: [0.0, 0.0, 133.75]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3454, 0.349, 0.0]
  rpy_deg: [0.0, -0.01, 71.89]
  scale: 0.9
- class: chips_can
  xyz: [-0.0245, 0.0417, 0.0]
  rpy_deg: [0.0, 0.0, -79.37]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3245, 0.239, 0.0]
  rpy_deg: [0.0, 0.0, 119.71]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3723, 0.3156, 0.0]
  rpy_deg: [0.0, 0.0, 7.08]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0598, 0.2405, 0.0]
  rpy_deg: [0.0, 0.0, -148.56]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0701, 0.1595, 0.0]
  rpy_deg: [0.0, 0.0, -121.15]
  scale: 1.0
