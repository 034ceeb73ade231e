format: msdm-scene/1
name: dense_1000034
objects:
- class: potted_meat_can
  xyz: [0.0882, 0.2363, 0.0]
  rpy_deg: [0.0, -0.01, 126.9]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0732, 0.0798, 0.0]
  rpy_deg: [0.0, 0.0, 159.81]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0598, 0.2165, 0.0]
  rpy_deg: [-0.01, 0.0, 75.69]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2326, 0.1963, 0.0]
  rpy_deg: [0.0, 0.0, 37.33]
  scale: 0.9
- class: chips_can
  xyz: [0.1539, 0.1914, 0.0]
  rpy_deg: [0.0, 0.0, 14.75]
  scale: 1.1
- class: chips_can
  xyz: [-0.2058, 0.0791, 0.0]
  rpy_deg: [0.0, 0.0, 167.37]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1936, 0.2637, 0.0]
  rpy_deg: [0.0, 0.0, -81.11]
  scale: 0.9
- class: cracker_box
  xyz: [0.3067, 0.0871, 0.0]
  rpy_deg: [0.0, 0.0, 154.64]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2338, 0.3341, 0.0]
  rpy_deg: [0.0, -0.01, -62.63]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3322, 0.2216, 0.0]
  rpy_deg: [0.0, 0.0, 44.89]
  scale: 0.9
- class: cracker_box
  xyz: [-0.3075, 0.1546, 0.0]
  rpy_deg: [0.0, 0.0, 12.96]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.132, 0.134, 0.0]
  rpy_deg: [0.0, 0.0, 39.3]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1907, 0.2724, 0.0]
  rpy_deg: [0.0, 0.0, -46.18]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0962, 0.0718, 0.0]
  rpy_deg: [0.0, 0.0, 124.6]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.104, 0.3489, 0.0]
  rpy_deg: [0.0, 0.0, 178.23]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1903, 0.0562, 0.0]
  rpy_deg: [0.0, 0.0, -115.95]
  scale: 0.9
- class: master_chef_can
  xyz: [0.3377, 0.3358, 0.0]
  rpy_deg: [0.0, 0.0, -56.5]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.318, 0.3252, 0.0]
  rpy_deg: [0.0, 0.0, -36.6]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0416, 0.2694, 0.0]
  rpy_deg: [0.0, 0.0, -109.22]
  scale: 0.9
- class: chips_can
  xyz: [0.0085, 0.109, 0.0]
  rpy_deg: [0.0, 0.0, -8.85]
  scale: 1.0
- class: mug
  xyz: [0.022, 0.349, 0.0]
  rpy_deg: [0.0, 0.0, -29.16]
  scale: 1.0
- class: wood_block
  xyz: [0.1355, 0.3351, 0.0]
  rpy_deg: [0.0, 0.0, -36.26]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2406, 0.2059, 0.0]
  rpy_deg: [0.0, 0.0, -10.42]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.22, 0.1182, 0.0]
  rpy_deg: [0.0, 0.01, 49.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2432, 0.3312, 0.0]
  rpy_deg: [0.0, 0.0, -52.03]
  scale: 0.9
