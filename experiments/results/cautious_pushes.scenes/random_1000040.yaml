format: msdm-scene/1
name: random_1000040
objects:
- class: wood_block
  xyz: [-0.2554, 0.1286, 0.0467]
  rpy_deg: [-153.49, 90.0, -37.88]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2298, 0.0805, 0.0]
  rpy_deg: [0.0, 0.0, -58.79]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0596, 0.078, 0.0]
  rpy_deg: [0.0, 0.0, -90.15]
  scale: 0.9
