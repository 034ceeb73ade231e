format: msdm-scene/1
name: random_1000007
objects:
- class: wood_block
  xyz: [-0.196, 0.1419, 0.0467]
  rpy_deg: [142.78, 89.99, 120.78]
  scale: 1.1
- class: chips_can
  xyz: [0.3328, 0.3032, 0.0]
  rpy_deg: [0.0, 0.0, -41.32]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2697, 0.1862, 0.0]
  rpy_deg: [0.0, 0.0, 118.34]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.2303, 0.186, 0.0]
  rpy_deg: [0.0, 0.0, -25.31]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0601, 0.1692, 0.0]
  rpy_deg: [0.0, 0.0, 16.58]
  scale: 1.0
- class: wood_block
  xyz: [0.1621, 0.2457, 0.0]
  rpy_deg: [0.0, 0.0, -42.21]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1128, 0.0552, 0.0]
  rpy_deg: [0.0, 0.0, -109.48]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3019, 0.1172, 0.0]
  rpy_deg: [0.0, 0.0, -153.24]
  scale: 1.0
- class: mug
  xyz: [-0.0037, 0.3458, 0.0]
  rpy_deg: [0.0, 0.0, -135.56]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2523, 0.3075, 0.0]
  rpy_deg: [0.0, 0.0, -23.71]
  scale: 1.0
- class: wood_block
  xyz: [-0.3199, 0.0836, 0.0]
  rpy_deg: [0.0, 0.0, -103.46]
  scale: 1.1
- class: windex_bottle
  xyz: [0.092, 0.3439, 0.0]
  rpy_deg: [0.0, 0.0, -0.99]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1188, 0.2327, 0.0]
  rpy_deg: [0.0, 0.0, -6.16]
  scale: 1.1
- class: mug
  xyz: [-0.0042, 0.2409, 0.0]
  rpy_deg: [0.0, 0.0, 2.47]
  scale: 0.9
- class: chips_can
  xyz: [-0.1178, 0.3389, 0.0]
  rpy_deg: [0.0, 0.0, 30.03]
  scale: 1.0
