format: msdm-scene/1
name: hard_6000064
objects:
- class: gelatin_box
  xyz: [-0.1733, 0.3003, 0.0]
  rpy_deg: [0.0, 0.0, 116.63]
  scale: 0.9
- class: cracker_box
  xyz: [0.0158, 0.0984, 0.0]
  rpy_deg: [0.0, 0.0, -44.67]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2962, 0.0981, 0.0]
  rpy_deg: [0.0, 0.0, -27.28]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2387, 0.0873, 0.0]
  rpy_deg: [0.0, 0.0, 15.2]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1931, 0.2615, 0.0]
  rpy_deg: [0.0, 0.0, 179.75]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2658, 0.3241, 0.0]
  rpy_deg: [0.0, 0.0, 6.53]
  scale: 1.1
- class: mug
  xyz: [-0.3209, 0.3165, 0.0]
  rpy_deg: [0.0, 0.0, -151.03]
  scale: 0.9
- class: master_chef_can
  xyz: [0.0802, 0.3357, 0.0]
  rpy_deg: [0.0, 0.0, 16.03]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.103, 0.2508, 0.0]
  rpy_deg: [0.0, 0.0, 60.7]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1795, 0.1155, 0.0]
  rpy_deg: [0.0, 0.0, -7.21]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0031, 0.2787, 0.0]
  rpy_deg: [0.0, 0.0, -161.95]
  scale: 0.9
- class: pudding_box
  xyz: [0.3757, 0.2558, 0.0]
  rpy_deg: [0.0, 0.0, 177.56]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0661, 0.1527, 0.0]
  rpy_deg: [0.0, 0.0, -91.25]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1465, 0.0621, 0.0]
  rpy_deg: [0.0, 0.0, -99.67]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3437, 0.0955, 0.0]
  rpy_deg: [0.0, 0.0, 158.26]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0929, 0.3408, 0.0]
  rpy_deg: [0.0, 0.0, 74.4]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2569, 0.2479, 0.0]
  rpy_deg: [0.0, 0.0, -135.95]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.172, 0.3485, 0.0]
  rpy_deg: [0.0, 0.0, 168.46]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1987, 0.162, 0.0]
  rpy_deg: [0.0, 0.0, -104.86]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1028, 0.2554, 0.0]
  rpy_deg: [0.0, 0.0, 22.31]
  scale: 1.0
- class: pudding_box
  xyz: [0.3528, 0.3387, 0.0]
  rpy_deg: [0.0, 0.0, -34.99]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3058, 0.2467, 0.0]
  rpy_deg: [0.0, 0.0, -67.17]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2474, 0.3429, 0.0]
  rpy_deg: [0.0, 0.0, 3.96]
  scale: 0.9
- class: chips_can
  xyz: [0.0969, 0.0504, 0.0]
  rpy_deg: [0.0, 0.0, 178.96]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3221, 0.1724, 0.0]
  rpy_deg: [0.0, 0.0, 89.82]
  scale: 1.0
