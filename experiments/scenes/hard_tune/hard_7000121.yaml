format: msdm-scene/1
name: hard_7000121
objects:
- class: cracker_box
  xyz: [0.2489, 0.1037, 0.0]
  rpy_deg: [0.0, 0.0, 151.88]
  scale: 1.1
- class: pudding_box
  xyz: [0.3362, 0.3258, 0.0]
  rpy_deg: [0.0, 0.0, 82.32]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0591, 0.353, 0.0]
  rpy_deg: [0.0, 0.0, 44.32]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0472, 0.0957, 0.0]
  rpy_deg: [0.0, 0.0, -40.64]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1929, 0.0784, 0.0]
  rpy_deg: [0.0, 0.0, -56.34]
  scale: 0.9
- class: mug
  xyz: [-0.1221, 0.3053, 0.0]
  rpy_deg: [0.0, 0.0, -59.53]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2354, 0.3137, 0.0]
  rpy_deg: [0.0, 0.0, -55.24]
  scale: 1.0
- class: mug
  xyz: [0.2365, 0.2814, 0.0]
  rpy_deg: [0.0, 0.0, 174.17]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0311, 0.3053, 0.0]
  rpy_deg: [0.0, 0.0, -141.49]
  scale: 1.1
- class: mug
  xyz: [-0.349, 0.3257, 0.0]
  rpy_deg: [0.0, 0.0, -108.54]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1608, 0.3701, 0.0]
  rpy_deg: [0.0, 0.0, 89.62]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.032, 0.2483, 0.0]
  rpy_deg: [0.0, 0.0, -19.27]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3378, 0.2702, 0.0]
  rpy_deg: [0.0, 0.0, -58.11]
  scale: 1.0
- class: cracker_box
  xyz: [0.1017, 0.1243, 0.0]
  rpy_deg: [0.0, 0.0, -48.33]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.3031, 0.1254, 0.0]
  rpy_deg: [0.0, 0.0, 139.33]
  scale: 1.1
- class: sugar_box
  xyz: [0.1435, 0.0642, 0.0]
  rpy_deg: [0.0, 0.0, 159.23]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1341, 0.2892, 0.0]
  rpy_deg: [0.0, 0.0, 110.8]
  scale: 1.0
- class: sugar_box
  xyz: [0.3506, 0.0964, 0.0]
  rpy_deg: [0.0, 0.0, 12.61]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3189, 0.2428, 0.0]
  rpy_deg: [0.0, 0.0, -168.2]
  scale: 0.9
- class: sugar_box
  xyz: [0.0334, 0.1696, 0.0]
  rpy_deg: [0.0, 0.0, 74.9]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.219, 0.2338, 0.0]
  rpy_deg: [0.0, 0.0, 87.71]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0555, 0.3404, 0.0]
  rpy_deg: [0.0, 0.0, -13.31]
  scale: 0.9
- class: sugar_box
  xyz: [0.3166, 0.0516, 0.0]
  rpy_deg: [0.0, 0.0, 20.03]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1414, 0.1718, 0.0]
  rpy_deg: [0.0, 0.0, 92.71]
  scale: 0.9
