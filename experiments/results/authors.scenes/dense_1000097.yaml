format: msdm-scene/1
name: dense_1000097
objects:
- class: mustard_bottle
  xyz: [0.1186, 0.3076, 0.0]
  rpy_deg: [0.0, 0.0, 46.81]
  scale: 1.0
- class: wood_block
  xyz: [-0.0985, 0.229, 0.0]
  rpy_deg: [0.0, 0.0, 134.1]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0033, 0.3315, 0.0]
  rpy_deg: [0.0, 0.0, -165.17]
  scale: 1.1
- class: pudding_box
  xyz: [0.2078, 0.2343, 0.0]
  rpy_deg: [0.0, 0.0, -73.6]
  scale: 1.0
- class: cracker_box
  xyz: [-0.073, 0.1117, 0.0]
  rpy_deg: [0.0, 0.0, -64.65]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2882, 0.0708, 0.0]
  rpy_deg: [0.0, 0.0, -47.91]
  scale: 1.1
- class: cracker_box
  xyz: [-0.2427, 0.2075, 0.0]
  rpy_deg: [0.0, 0.0, -172.56]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2048, 0.3471, 0.0]
  rpy_deg: [0.0, 0.0, -133.68]
  scale: 0.9
- class: mug
  xyz: [0.139, 0.0692, 0.0]
  rpy_deg: [0.0, 0.0, -16.17]
  scale: 1.0
- class: cracker_box
  xyz: [0.3637, 0.1027, 0.0]
  rpy_deg: [0.0, 0.0, -177.33]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1499, 0.3111, 0.0]
  rpy_deg: [0.0, 0.01, 36.56]
  scale: 0.9
- class: chips_can
  xyz: [0.349, 0.3148, 0.0]
  rpy_deg: [0.0, 0.0, -93.28]
  scale: 1.1
- class: mug
  xyz: [0.0408, 0.1781, 0.0]
  rpy_deg: [0.0, 0.0, -18.2]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2677, 0.1629, 0.0]
  rpy_deg: [0.0, 0.0, -164.33]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2689, 0.0637, 0.0]
  rpy_deg: [0.0, 0.0, -40.55]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2872, 0.3311, 0.0]
  rpy_deg: [0.0, 0.0, 15.99]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3094, 0.1958, 0.0]
  rpy_deg: [0.0, 0.0, 42.06]
  scale: 0.9
- class: cracker_box
  xyz: [0.1237, 0.1908, 0.0]
  rpy_deg: [0.0, 0.0, -138.49]
  scale: 0.9
- class: sugar_box
  xyz: [0.0354, 0.0419, 0.0]
  rpy_deg: [0.0, 0.0, 57.42]
  scale: 0.9
- class: chips_can
  xyz: [-0.356, 0.1178, 0.0]
  rpy_deg: [0.0, 0.0, -72.86]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0246, 0.2589, 0.0]
  rpy_deg: [0.0, 0.0, -147.95]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0804, 0.3308, 0.0]
  rpy_deg: [0.0, 0.0, 173.99]
  scale: 1.0
