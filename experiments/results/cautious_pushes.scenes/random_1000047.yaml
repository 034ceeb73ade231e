format: msdm-scene/1
name: random_1000047
objects:
- class: master_chef_can
  xyz: [0.091, 0.0755, 0.0454]
  rpy_deg: [90.04, -0.15, -113.28]
  scale: 0.9
