format: msdm-scene/1
name: random_1000008
objects:
- class: chips_can
  xyz: [0.03, 0.2656, 0.0]
  rpy_deg: [0.0, 0.0, 165.02]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.3214, 0.107, 0.0]
  rpy_deg: [0.0, 0.0, 167.63]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2709, 0.2575, 0.0]
  rpy_deg: [0.0, 0.0, 45.76]
  scale: 0.9
- class: chips_can
  xyz: [0.0249, 0.129, 0.0]
  rpy_deg: [0.0, 0.0, 121.88]
  scale: 1.1
- class: chips_can
  xyz: [-0.1082, 0.2464, 0.0]
  rpy_deg: [0.0, 0.0, 134.66]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0429, 0.3396, 0.0]
  rpy_deg: [0.0, 0.0, 151.92]
  scale: 0.9
- class: wood_block
  xyz: [-0.2036, 0.2549, 0.0467]
  rpy_deg: [93.95, 89.99, -24.31]
  scale: 1.1
- class: chips_can
  xyz: [0.335, 0.3218, 0.0]
  rpy_deg: [0.0, 0.0, 127.35]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1632, 0.112, 0.0]
  rpy_deg: [0.0, 0.01, -143.75]
  scale: 1.0
- class: sugar_box
  xyz: [0.1018, 0.3368, 0.0]
  rpy_deg: [0.0, 0.0, 43.76]
  scale: 1.1
- class: pudding_box
  xyz: [0.2409, 0.092, 0.0]
  rpy_deg: [0.0, 0.0, 15.87]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1547, 0.3237, 0.0]
  rpy_deg: [0.0, 0.0, 162.87]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0482, 0.0526, 0.056]
  rpy_deg: [90.0, 0.0, -124.71]
  scale: 1.1
- class: cracker_box
  xyz: [0.1849, 0.2724, 0.0]
  rpy_deg: [0.0, 0.0, 168.03]
  scale: 1.0
