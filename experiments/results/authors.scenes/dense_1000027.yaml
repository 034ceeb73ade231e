format: msdm-scene/1
name: dense_1000027
objects:
- class: mug
  xyz: [-0.3507, 0.1204, 0.0]
  rpy_deg: [0.0, 0.0, -5.37]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0413, 0.241, 0.0]
  rpy_deg: [0.0, -0.01, -92.06]
  scale: 1.1
- class: mug
  xyz: [0.1124, 0.218, 0.0]
  rpy_deg: [0.0, 0.0, -59.92]
  scale: 0.9
- class: master_chef_can
  xyz: [0.3487, 0.2284, 0.0]
  rpy_deg: [0.0, 0.0, 81.21]
  scale: 0.9
- class: mug
  xyz: [-0.0132, 0.1024, 0.0]
  rpy_deg: [0.0, 0.0, 101.51]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2068, 0.159, 0.0]
  rpy_deg: [0.0, 0.0, -34.85]
  scale: 1.0
- class: chips_can
  xyz: [-0.0831, 0.343, 0.0]
  rpy_deg: [0.0, 0.0, -113.79]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1349, 0.0921, 0.0]
  rpy_deg: [0.0, 0.0, 64.31]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2924, 0.3339, 0.0]
  rpy_deg: [0.0, 0.0, -103.76]
  scale: 1.0
- class: wood_block
  xyz: [-0.2387, 0.2627, 0.0]
  rpy_deg: [0.0, 0.0, -118.71]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2974, 0.0482, 0.0]
  rpy_deg: [0.0, 0.0, -87.58]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2436, 0.2321, 0.0]
  rpy_deg: [0.0, 0.0, -21.97]
  scale: 1.0
- class: chips_can
  xyz: [0.0607, 0.3338, 0.0]
  rpy_deg: [0.0, 0.0, 85.78]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1568, 0.3036, 0.0]
  rpy_deg: [0.0, 0.0, -135.73]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.115, 0.1065, 0.0]
  rpy_deg: [0.0, 0.0, 165.76]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3551, 0.3133, 0.0]
  rpy_deg: [0.0, 0.0, -171.97]
  scale: 1.0
- class: wood_block
  xyz: [0.2902, 0.1392, 0.0]
  rpy_deg: [0.0, 0.0, 101.84]
  scale: 0.9
- class: chips_can
  xyz: [-0.2875, 0.0578, 0.0]
  rpy_deg: [0.0, 0.0, 148.32]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0515, 0.141, 0.0]
  rpy_deg: [0.0, 0.0, 21.09]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.341, 0.1906, 0.0]
  rpy_deg: [0.0, 0.0, -60.11]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1963, 0.1498, 0.0]
  rpy_deg: [0.0, 0.0, -75.65]
  scale: 0.9
- class: mug
  xyz: [-0.1376, 0.2347, 0.0]
  rpy_deg: [0.0, 0.0, 75.15]
  scale: 1.0
