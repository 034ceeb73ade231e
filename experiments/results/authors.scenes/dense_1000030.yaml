format: msdm-scene/1
name: dense_1000030
objects:
- class: master_chef_can
  xyz: [-0.1331, 0.348, 0.0]
  rpy_deg: [0.0, 0.0, -87.2]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0345, 0.0646, 0.0]
  rpy_deg: [0.0, 0.0, 64.06]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0086, 0.1734, 0.0]
  rpy_deg: [0.0, 0.0, -123.03]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1272, 0.1277, 0.0]
  rpy_deg: [0.0, 0.0, 147.63]
  scale: 1.0
- class: pudding_box
  xyz: [0.0958, 0.3366, 0.0]
  rpy_deg: [0.0, 0.0, -108.33]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1834, 0.1894, 0.0]
  rpy_deg: [0.0, 0.0, 81.54]
  scale: 0.9
- class: cracker_box
  xyz: [0.1864, 0.1899, 0.0]
  rpy_deg: [0.0, 0.0, -130.53]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2405, 0.3165, 0.0]
  rpy_deg: [0.0, 0.0, -70.91]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2979, 0.085, 0.0]
  rpy_deg: [0.0, 0.0, -19.61]
  scale: 1.1
- class: mug
  xyz: [-0.2999, 0.2745, 0.0]
  rpy_deg: [0.0, 0.0, 61.9]
  scale: 1.0
- class: mug
  xyz: [0.0911, 0.0658, 0.0]
  rpy_deg: [0.0, 0.0, 157.72]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3243, 0.1657, 0.0]
  rpy_deg: [0.0, 0.0, 90.95]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2727, 0.0491, 0.0]
  rpy_deg: [0.01, 0.0, -52.08]
  scale: 1.0
- class: pudding_box
  xyz: [0.3299, 0.156, 0.0]
  rpy_deg: [0.0, 0.0, -1.14]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3125, 0.3598, 0.0]
  rpy_deg: [0.0, 0.0, 107.15]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0872, 0.2751, 0.0]
  rpy_deg: [0.0, 0.0, -175.55]
  scale: 1.0
- class: pudding_box
  xyz: [-0.214, 0.2584, 0.0]
  rpy_deg: [0.0, 0.0, 137.26]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0585, 0.286, 0.0]
  rpy_deg: [0.0, 0.0, 172.37]
  scale: 0.9
- class: pudding_box
  xyz: [0.3153, 0.3336, 0.0]
  rpy_deg: [0.0, 0.0, 12.38]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0219, 0.3553, 0.0]
  rpy_deg: [0.0, 0.0, 93.41]
  scale: 0.9
- class: chips_can
  xyz: [-0.2209, 0.3517, 0.0]
  rpy_deg: [0.0, 0.0, 65.05]
  scale: 0.9
- class: chips_can
  xyz: [0.1808, 0.0593, 0.0]
  rpy_deg: [0.0, 0.0, 92.18]
  scale: 1.1
