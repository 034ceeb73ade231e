format: msdm-scene/1
name: hc_08_alcove
objects:
- class: potted_meat_can
  xyz: [-0.0025, 0.3415, 0.0]
  rpy_deg: [0.0, 0.0, 24.34]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0535, 0.243, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.052, 0.2355, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0983, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0932, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.094, 0.1008, 0.0]
  rpy_deg: [0.0, 0.0, 199.56]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0046, 0.1526, 0.0]
  rpy_deg: [0.0, 0.0, 346.47]
  scale: 1.0
