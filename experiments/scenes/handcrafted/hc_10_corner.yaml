format: msdm-scene/1
name: hc_10_corner
objects:
- class: gelatin_box
  xyz: [-0.382, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.3535, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2545, 0.262, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0648, 0.2848, 0.0]
  rpy_deg: [0.0, 0.0, 312.33]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2733, 0.1696, 0.0]
  rpy_deg: [0.0, 0.0, 212.98]
  scale: 1.0
