format: msdm-scene/1
name: hc_23_alcove
objects:
- class: gelatin_box
  xyz: [0.1271, 0.3517, 0.0]
  rpy_deg: [0.0, 0.0, 26.26]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0316, 0.2509, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1336, 0.2509, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [0.2291, 0.2609, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [0.0493, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2115, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: mug
  xyz: [-0.1893, 0.1502, 0.0]
  rpy_deg: [0.0, 0.0, 51.44]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3256, 0.2996, 0.0]
  rpy_deg: [0.0, 0.0, 300.51]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2654, 0.2491, 0.0]
  rpy_deg: [0.0, 0.0, 41.29]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3099, 0.0979, 0.0]
  rpy_deg: [0.0, 0.0, 274.93]
  scale: 1.0
