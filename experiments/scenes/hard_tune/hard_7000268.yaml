format: msdm-scene/1
name: hard_7000268
objects:
- class: sugar_box
  xyz: [-0.2684, 0.1425, 0.0]
  rpy_deg: [0.0, 0.0, 131.91]
  scale: 0.9
- class: cracker_box
  xyz: [0.1962, 0.1379, 0.0]
  rpy_deg: [0.0, 0.0, -87.72]
  scale: 0.9
- class: wood_block
  xyz: [0.068, 0.1124, 0.0]
  rpy_deg: [0.0, 0.0, -162.57]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1777, 0.0974, 0.0]
  rpy_deg: [0.0, -0.01, 118.36]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1943, 0.2502, 0.0]
  rpy_deg: [0.0, 0.0, 51.38]
  scale: 1.1
- class: wood_block
  xyz: [0.3101, 0.0813, 0.0]
  rpy_deg: [0.0, 0.0, -12.55]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1459, 0.3527, 0.0]
  rpy_deg: [0.0, 0.0, 10.91]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2935, 0.3339, 0.0]
  rpy_deg: [0.0, 0.0, 129.32]
  scale: 1.0
- class: cracker_box
  xyz: [-0.3486, 0.1116, 0.0]
  rpy_deg: [0.0, 0.0, -16.31]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.088, 0.2643, 0.0]
  rpy_deg: [0.0, 0.0, 53.8]
  scale: 0.9
- class: wood_block
  xyz: [-0.0388, 0.0714, 0.0]
  rpy_deg: [0.0, 0.0, 108.26]
  scale: 0.9
- class: sugar_box
  xyz: [0.2075, 0.0348, 0.0]
  rpy_deg: [0.0, 0.0, 71.34]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0165, 0.3255, 0.0]
  rpy_deg: [0.0, 0.0, -20.87]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1022, 0.2434, 0.0]
  rpy_deg: [0.0, 0.0, -87.75]
  scale: 1.0
- class: sugar_box
  xyz: [0.3373, 0.1649, 0.0]
  rpy_deg: [0.0, 0.0, -76.75]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1424, 0.3392, 0.0]
  rpy_deg: [0.0, 0.0, -138.46]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2668, 0.2712, 0.0]
  rpy_deg: [0.0, 0.0, 177.7]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0154, 0.154, 0.0]
  rpy_deg: [0.0, 0.0, -58.91]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2176, 0.3331, 0.0]
  rpy_deg: [0.0, -0.01, -130.19]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3408, 0.3163, 0.0]
  rpy_deg: [0.0, 0.0, -142.2]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2959, 0.233, 0.0]
  rpy_deg: [0.0, 0.0, -78.94]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0474, 0.3248, 0.0]
  rpy_deg: [0.0, 0.0, 157.87]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0048, 0.241, 0.0]
  rpy_deg: [0.0, 0.01, 93.45]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1871, 0.2417, 0.0]
  rpy_deg: [0.0, 0.0, 149.67]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3628, 0.3262, 0.0]
  rpy_deg: [0.0, 0.0, 3.09]
  scale: 0.9
