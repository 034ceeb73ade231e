format: msdm-scene/1
name: dense_1000024
objects:
- class: potted_meat_can
  xyz: [0.1983, 0.0984, 0.0]
  rpy_deg: [0.0, -0.01, 84.78]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0984, 0.1804, 0.0]
  rpy_deg: [0.0, 0.0, 16.34]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2328, 0.2138, 0.0]
  rpy_deg: [0.0, 0.0, -159.5]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2675, 0.2276, 0.0]
  rpy_deg: [0.0, 0.0, -29.77]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3121, 0.1677, 0.0]
  rpy_deg: [0.0, 0.0, -131.21]
  scale: 1.0
- class: cracker_box
  xyz: [0.0432, 0.1003, 0.0]
  rpy_deg: [0.0, 0.0, -26.43]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1463, 0.214, 0.0]
  rpy_deg: [0.0, 0.0, -113.31]
  scale: 1.0
- class: cracker_box
  xyz: [0.2464, 0.3578, 0.0]
  rpy_deg: [0.0, 0.0, -89.64]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3211, 0.3161, 0.0]
  rpy_deg: [0.0, 0.0, 90.68]
  scale: 1.1
- class: chips_can
  xyz: [-0.0535, 0.2937, 0.0]
  rpy_deg: [0.0, 0.0, 133.54]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2749, 0.0383, 0.0]
  rpy_deg: [0.0, 0.0, 174.1]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0528, 0.1151, 0.0]
  rpy_deg: [0.0, 0.0, -89.87]
  scale: 0.9
- class: mug
  xyz: [0.0866, 0.3296, 0.0]
  rpy_deg: [0.0, 0.0, -114.4]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1837, 0.0585, 0.0]
  rpy_deg: [0.0, 0.0, -128.36]
  scale: 1.0
- class: wood_block
  xyz: [-0.1985, 0.1933, 0.0]
  rpy_deg: [0.0, 0.0, 89.97]
  scale: 1.0
- class: pudding_box
  xyz: [-0.0134, 0.2201, 0.0]
  rpy_deg: [0.0, 0.01, 105.1]
  scale: 0.9
- class: wood_block
  xyz: [0.3263, 0.2223, 0.0]
  rpy_deg: [0.0, 0.0, -111.84]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3387, 0.111, 0.0]
  rpy_deg: [0.0, 0.0, -53.64]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1471, 0.2897, 0.0]
  rpy_deg: [0.0, 0.0, 20.94]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1919, 0.3379, 0.0]
  rpy_deg: [0.0, 0.0, -31.34]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3407, 0.0798, 0.0]
  rpy_deg: [0.0, 0.0, -164.43]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0159, 0.3235, 0.0]
  rpy_deg: [0.0, 0.0, -176.95]
  scale: 0.9
- class: sugar_box
  xyz: [0.1795, 0.0404, 0.0]
  rpy_deg: [0.0, 0.0, -103.07]
  scale: 1.1
- class: sugar_box
  xyz: [0.3639, 0.3295, 0.0]
  rpy_deg: [0.0, 0.0, -173.65]
  scale: 1.0
- class: chips_can
  xyz: [-0.0917, 0.0406, 0.0]
  rpy_deg: [0.0, 0.0, 88.61]
  scale: 0.9
