format: msdm-scene/1
name: random_1000074
objects:
- class: cracker_box
  xyz: [0.1052, 0.211, 0.0]
  rpy_deg: [0.0, 0.0, -143.6]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0817, 0.2544, 0.0]
  rpy_deg: [0.0, 0.0, 127.24]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2764, 0.0979, 0.0]
  rpy_deg: [0.0, 0.0, 120.6]
  scale: 0.9
- class: wood_block
  xyz: [-0.2808, 0.2765, 0.0]
  rpy_deg: [0.0, 0.0, -34.08]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0966, 0.3423, 0.0]
  rpy_deg: [0.0, 0.0, 0.97]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0309, 0.1084, 0.0]
  rpy_deg: [0.0, 0.0, -161.91]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3311, 0.1413, 0.0]
  rpy_deg: [0.0, 0.0, -92.29]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1489, 0.0794, 0.0]
  rpy_deg: [0.0, 0.0, -25.35]
  scale: 1.0
- class: chips_can
  xyz: [0.3263, 0.3139, 0.0]
  rpy_deg: [0.0, 0.0, 99.74]
  scale: 1.0
- class: sugar_box
  xyz: [0.2897, 0.229, 0.0]
  rpy_deg: [0.0, 0.0, 56.2]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1544, 0.0824, 0.0]
  rpy_deg: [0.0, 0.0, -64.53]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1844, 0.3347, 0.0]
  rpy_deg: [0.0, 0.0, 84.29]
  scale: 0.9
- class: mug
  xyz: [-0.308, 0.1746, 0.0]
  rpy_deg: [0.0, 0.0, -160.54]
  scale: 1.0
