format: msdm-scene/1
name: hard_6000036
objects:
- class: wood_block
  xyz: [-0.2821, 0.1011, 0.0]
  rpy_deg: [0.0, 0.0, 37.82]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1169, 0.3521, 0.0]
  rpy_deg: [0.0, 0.0, 6.76]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0791, 0.088, 0.0]
  rpy_deg: [0.0, 0.0, 133.08]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1901, 0.2725, 0.0]
  rpy_deg: [0.0, 0.0, -47.71]
  scale: 0.9
- class: wood_block
  xyz: [0.0265, 0.0788, 0.0]
  rpy_deg: [0.0, 0.0, 136.39]
  scale: 0.9
- class: cracker_box
  xyz: [0.1429, 0.12, 0.0]
  rpy_deg: [0.0, 0.01, -121.77]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0812, 0.2971, 0.0]
  rpy_deg: [0.0, 0.0, -132.17]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1891, 0.1422, 0.0]
  rpy_deg: [0.0, 0.0, -138.68]
  scale: 1.1
- class: chips_can
  xyz: [0.2795, 0.0833, 0.0]
  rpy_deg: [0.0, 0.0, -147.78]
  scale: 1.1
- class: chips_can
  xyz: [0.3392, 0.1365, 0.0]
  rpy_deg: [0.0, 0.0, 17.4]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.343, 0.3026, 0.0]
  rpy_deg: [0.0, 0.0, 16.25]
  scale: 1.0
- class: mug
  xyz: [0.3529, 0.2931, 0.0]
  rpy_deg: [0.0, 0.0, -146.38]
  scale: 1.0
- class: chips_can
  xyz: [0.2263, 0.1658, 0.0]
  rpy_deg: [0.0, 0.0, 77.91]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0091, 0.1737, 0.0]
  rpy_deg: [0.0, 0.0, 96.83]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1608, 0.2838, 0.0]
  rpy_deg: [0.0, 0.0, -82.2]
  scale: 0.9
- class: chips_can
  xyz: [-0.3557, 0.1471, 0.0]
  rpy_deg: [0.0, 0.0, -5.2]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0318, 0.3216, 0.0]
  rpy_deg: [0.0, 0.0, -119.35]
  scale: 0.9
- class: chips_can
  xyz: [-0.359, 0.0467, 0.0]
  rpy_deg: [0.0, 0.0, 141.94]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1609, 0.0341, 0.0]
  rpy_deg: [0.0, 0.0, 106.51]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0215, 0.2352, 0.0]
  rpy_deg: [0.0, 0.01, 119.13]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2328, 0.2948, 0.0]
  rpy_deg: [0.0, 0.0, 175.25]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2825, 0.3026, 0.0]
  rpy_deg: [0.0, 0.0, -160.23]
  scale: 1.0
- class: chips_can
  xyz: [0.3517, 0.0391, 0.0]
  rpy_deg: [0.0, 0.0, -115.56]
  scale: 0.9
