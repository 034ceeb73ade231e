format: msdm-scene/1
name: random_1000056
objects:
- class: mug
  xyz: [-0.1943, 0.236, 0.0]
  rpy_deg: [0.0, 0.0, -177.56]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1442, 0.0766, 0.0]
  rpy_deg: [0.0, 0.0, -25.53]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0832, 0.2048, 0.0]
  rpy_deg: [0.0, -0.01, -113.16]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3303, 0.1781, 0.0]
  rpy_deg: [0.0, 0.0, -31.59]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0391, 0.1019, 0.0]
  rpy_deg: [0.0, 0.0, -82.84]
  scale: 1.0
- class: mug
  xyz: [0.2593, 0.0816, 0.0]
  rpy_deg: [0.0, 0.0, 153.39]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1911, 0.3217, 0.0]
  rpy_deg: [0.0, 0.0, 139.19]
  scale: 1.1
- class: cracker_box
  xyz: [0.0191, 0.2822, 0.0]
  rpy_deg: [0.0, 0.0, -33.44]
  scale: 1.1
- class: cracker_box
  xyz: [0.2676, 0.1824, 0.0]
  rpy_deg: [0.0, 0.0, -128.21]
  scale: 1.0
