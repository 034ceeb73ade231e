format: msdm-scene/1
name: dense_1000036
objects:
- class: cracker_box
  xyz: [0.1696, 0.1206, 0.0]
  rpy_deg: [0.0, 0.0, -174.28]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1545, 0.1524, 0.0]
  rpy_deg: [0.0, 0.0, -93.2]
  scale: 1.0
- class: mug
  xyz: [-0.1402, 0.0613, 0.0]
  rpy_deg: [0.0, 0.0, -18.17]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0123, 0.2738, 0.0]
  rpy_deg: [0.0, 0.0, 48.76]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.289, 0.1223, 0.0]
  rpy_deg: [0.0, 0.0, 111.56]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0258, 0.1605, 0.0]
  rpy_deg: [0.0, 0.0, 136.38]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2015, 0.2392, 0.0]
  rpy_deg: [0.0, 0.0, 163.13]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2097, 0.252, 0.0]
  rpy_deg: [0.0, 0.0, 74.8]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2654, 0.0999, 0.0]
  rpy_deg: [0.0, 0.0, 16.44]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2718, 0.2127, 0.0]
  rpy_deg: [0.0, 0.0, -55.04]
  scale: 0.9
- class: wood_block
  xyz: [0.1194, 0.3417, 0.0]
  rpy_deg: [0.0, 0.0, -170.26]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.064, 0.0937, 0.0]
  rpy_deg: [0.0, 0.0, 29.29]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2939, 0.3063, 0.0]
  rpy_deg: [0.0, 0.0, 141.03]
  scale: 1.0
- class: pudding_box
  xyz: [0.0436, 0.0513, 0.0]
  rpy_deg: [0.0, 0.0, -66.06]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2626, 0.3489, 0.0]
  rpy_deg: [0.0, 0.0, -165.75]
  scale: 0.9
- class: mug
  xyz: [-0.089, 0.2616, 0.0]
  rpy_deg: [0.0, 0.0, 157.51]
  scale: 1.0
- class: mug
  xyz: [-0.153, 0.3428, 0.0]
  rpy_deg: [0.0, 0.0, -153.22]
  scale: 1.1
- class: chips_can
  xyz: [0.0377, 0.3411, 0.0]
  rpy_deg: [0.0, 0.0, -158.92]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3179, 0.0421, 0.0]
  rpy_deg: [0.0, 0.0, 87.86]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0957, 0.2517, 0.0]
  rpy_deg: [0.0, 0.0, -135.43]
  scale: 1.0
- class: mug
  xyz: [-0.3589, 0.1886, 0.0]
  rpy_deg: [0.0, 0.0, -81.63]
  scale: 0.9
- class: gelatin_box
  xyz: [0.329, 0.2846, 0.0]
  rpy_deg: [0.0, 0.0, 82.78]
  scale: 1.0
- class: pudding_box
  xyz: [0.3641, 0.1888, 0.0]
  rpy_deg: [0.0, 0.0, -171.83]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2799, 0.1802, 0.0]
  rpy_deg: [0.0, 0.0, -93.37]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0643, 0.359, 0.0]
  rpy_deg: [0.0, 0.0, -55.91]
  scale: 1.0
