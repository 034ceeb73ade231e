format: msdm-scene/1
name: random_1000090
objects:
- class: windex_bottle
  xyz: [-0.3194, 0.3285, 0.0]
  rpy_deg: [0.0, 0.0, 114.55]
  scale: 0.9
- class: wood_block
  xyz: [0.1978, 0.0799, 0.0]
  rpy_deg: [0.0, 0.0, 153.6]
  scale: 1.0
- class: wood_block
  xyz: [-0.1945, 0.2062, 0.0]
  rpy_deg: [0.0, 0.0, 38.76]
  scale: 1.0
- class: mug
  xyz: [-0.0969, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, 10.41]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0064, 0.1512, 0.0]
  rpy_deg: [0.0, 0.0, -99.26]
  scale: 1.1
- class: sugar_box
  xyz: [0.1398, 0.228, 0.0]
  rpy_deg: [0.0, 0.0, 50.47]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3508, 0.2414, 0.0]
  rpy_deg: [0.0, 0.0, -146.35]
  scale: 0.9
