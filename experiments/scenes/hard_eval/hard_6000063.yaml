format: msdm-scene/1
name: hard_6000063
objects:
- class: mustard_bottle
  xyz: [-0.1177, 0.1092, 0.0]
  rpy_deg: [0.0, 0.0, -150.05]
  scale: 1.1
- class: wood_block
  xyz: [0.2672, 0.1512, 0.0]
  rpy_deg: [0.0, 0.0, 179.54]
  scale: 1.1
- class: wood_block
  xyz: [-0.2687, 0.1213, 0.0]
  rpy_deg: [0.0, 0.0, -130.66]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0022, 0.0845, 0.0]
  rpy_deg: [0.0, 0.0, 56.29]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2722, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, -149.24]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.1191, 0.1305, 0.0]
  rpy_deg: [0.0, 0.0, -47.56]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0717, 0.2523, 0.0]
  rpy_deg: [0.0, 0.0, -176.47]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.0905, 0.2498, 0.0]
  rpy_deg: [0.0, 0.0, 161.35]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0118, 0.3388, 0.0]
  rpy_deg: [0.0, 0.0, -110.31]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1564, 0.315, 0.0]
  rpy_deg: [0.0, 0.0, -3.64]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3218, 0.289, 0.0]
  rpy_deg: [0.0, 0.0, -77.82]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2104, 0.2493, 0.0]
  rpy_deg: [0.0, 0.0, 120.02]
  scale: 1.0
- class: cracker_box
  xyz: [0.2033, 0.0455, 0.0]
  rpy_deg: [0.0, 0.0, -81.4]
  scale: 0.9
- class: chips_can
  xyz: [-0.1773, 0.0512, 0.0]
  rpy_deg: [0.0, 0.0, -174.23]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2354, 0.2736, 0.0]
  rpy_deg: [0.0, 0.0, 121.83]
  scale: 1.0
- class: mug
  xyz: [-0.3345, 0.2664, 0.0]
  rpy_deg: [0.0, 0.0, 123.87]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1312, 0.3419, 0.0]
  rpy_deg: [0.0, 0.0, 71.87]
  scale: 1.1
- class: chips_can
  xyz: [0.3529, 0.0495, 0.0]
  rpy_deg: [0.0, 0.0, 139.88]
  scale: 0.9
- class: mug
  xyz: [0.2529, 0.3585, 0.0]
  rpy_deg: [0.0, 0.0, 166.05]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3408, 0.2284, 0.0]
  rpy_deg: [0.0, 0.0, -88.13]
  scale: 1.1
- class: chips_can
  xyz: [0.0208, 0.1633, 0.0]
  rpy_deg: [0.0, 0.0, 47.25]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0045, 0.2669, 0.0]
  rpy_deg: [0.0, 0.0, 7.86]
  scale: 1.1
