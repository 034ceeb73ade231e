format: msdm-scene/1
name: random_1000055
objects:
- class: bleach_cleanser
  xyz: [-0.2195, 0.067, 0.0]
  rpy_deg: [0.0, 0.0, 39.03]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1799, 0.0551, 0.0]
  rpy_deg: [0.0, 0.0, 164.78]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.3325, 0.1461, 0.0]
  rpy_deg: [0.0, 0.0, 58.52]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0934, 0.2485, 0.0]
  rpy_deg: [0.0, 0.0, 144.07]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2695, 0.3627, 0.0]
  rpy_deg: [0.0, 0.0, 95.3]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2284, 0.2768, 0.0]
  rpy_deg: [0.0, 0.0, 162.39]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1076, 0.3108, 0.0]
  rpy_deg: [0.0, 0.0, -124.38]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1667, 0.2426, 0.0]
  rpy_deg: [0.0, 0.0, 0.56]
  scale: 0.9
- class: master_chef_can
  xyz: [0.211, 0.3198, 0.0]
  rpy_deg: [0.0, 0.0, -128.82]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3075, 0.1668, 0.0]
  rpy_deg: [0.0, 0.0, 52.34]
  scale: 0.9
- class: wood_block
  xyz: [-0.0501, 0.1981, 0.0]
  rpy_deg: [0.0, 0.0, -67.96]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3575, 0.3541, 0.0]
  rpy_deg: [-0.01, -0.01, 166.84]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2382, 0.1952, 0.0]
  rpy_deg: [0.0, 0.0, -52.42]
  scale: 0.9
- class: mug
  xyz: [-0.3396, 0.2721, 0.0]
  rpy_deg: [0.0, 0.0, 74.44]
  scale: 0.9
