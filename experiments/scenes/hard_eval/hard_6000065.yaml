format: msdm-scene/1
name: hard_6000065
objects:
- class: tuna_fish_can
  xyz: [-0.2851, 0.2848, 0.0]
  rpy_deg: [0.0, 0.0, 36.6]
  scale: 1.1
- class: cracker_box
  xyz: [-0.0102, 0.1433, 0.0]
  rpy_deg: [0.0, 0.0, -73.88]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.2517, 0.1243, 0.0]
  rpy_deg: [0.0, 0.0, -31.33]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2411, 0.3162, 0.0]
  rpy_deg: [0.0, 0.0, -178.58]
  scale: 1.0
- class: sugar_box
  xyz: [0.1888, 0.1052, 0.0]
  rpy_deg: [0.0, 0.0, -36.86]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0911, 0.3188, 0.0]
  rpy_deg: [0.0, 0.0, 146.77]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2981, 0.1047, 0.0]
  rpy_deg: [0.0, 0.0, 56.66]
  scale: 1.0
- class: chips_can
  xyz: [-0.3266, 0.0496, 0.0]
  rpy_deg: [0.0, 0.0, 56.99]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1231, 0.2608, 0.0]
  rpy_deg: [0.0, 0.0, -168.5]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0042, 0.2981, 0.0]
  rpy_deg: [0.0, 0.0, 163.61]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.219, 0.3528, 0.0]
  rpy_deg: [0.0, 0.0, -124.1]
  scale: 1.0
- class: mug
  xyz: [-0.1956, 0.2692, 0.0]
  rpy_deg: [0.0, 0.0, -56.18]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0663, 0.0437, 0.0]
  rpy_deg: [0.0, 0.0, 92.78]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3015, 0.2864, 0.0]
  rpy_deg: [0.0, 0.0, -5.75]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1262, 0.2471, 0.0]
  rpy_deg: [0.0, 0.01, -38.17]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0891, 0.0684, 0.0]
  rpy_deg: [0.0, 0.0, -159.56]
  scale: 1.1
- class: chips_can
  xyz: [-0.1625, 0.0782, 0.0]
  rpy_deg: [0.0, 0.0, 8.02]
  scale: 1.1
- class: chips_can
  xyz: [-0.3487, 0.1333, 0.0]
  rpy_deg: [0.0, 0.0, -109.39]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0788, 0.3417, 0.0]
  rpy_deg: [0.0, 0.0, -126.22]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3333, 0.3573, 0.0]
  rpy_deg: [0.0, 0.01, -93.72]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3506, 0.3307, 0.0]
  rpy_deg: [0.0, 0.0, -1.08]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3653, 0.2498, 0.0]
  rpy_deg: [0.0, 0.0, 91.31]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3568, 0.2547, 0.0]
  rpy_deg: [0.0, 0.0, -89.38]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0056, 0.2258, 0.0]
  rpy_deg: [-0.01, 0.0, 69.75]
  scale: 0.9
- class: chips_can
  xyz: [0.1414, 0.1654, 0.0]
  rpy_deg: [0.0, 0.0, 124.73]
  scale: 0.9
