format: msdm-scene/1
name: random_1000041
objects:
- class: windex_bottle
  xyz: [0.1443, 0.1438, 0.0]
  rpy_deg: [0.0, 0.0, -177.35]
  scale: 1.0
- class: wood_block
  xyz: [-0.1769, 0.0607, 0.0]
  rpy_deg: [0.0, 0.0, -132.04]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0168, 0.1684, 0.0]
  rpy_deg: [0.0, 0.0, 45.28]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2464, 0.382, 0.0275]
  rpy_deg: [-171.84, 90.0, 103.17]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0857, 0.3228, 0.0]
  rpy_deg: [0.0, 0.0, 106.56]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1616, 0.1746, 0.0]
  rpy_deg: [0.0, 0.0, -13.72]
  scale: 1.0
