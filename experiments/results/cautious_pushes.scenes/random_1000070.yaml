format: msdm-scene/1
name: random_1000070
objects:
- class: pudding_box
  xyz: [0.1998, 0.32, 0.0]
  rpy_deg: [0.01, 0.0, 153.03]
  scale: 1.0
- class: master_chef_can
  xyz: [0.0696, 0.2331, 0.0456]
  rpy_deg: [90.02, -2.61, -33.37]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1535, 0.2198, 0.0]
  rpy_deg: [0.0, 0.0, -136.19]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2912, 0.1958, 0.0]
  rpy_deg: [0.0, 0.0, -87.28]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2887, 0.1614, 0.0]
  rpy_deg: [0.0, 0.0, -140.96]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2724, 0.0542, 0.0]
  rpy_deg: [-0.01, -0.01, 94.49]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0457, 0.0691, 0.0]
  rpy_deg: [0.0, 0.0, 22.04]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0016, 0.2912, 0.0]
  rpy_deg: [0.0, 0.0, -20.96]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1729, 0.1144, 0.0]
  rpy_deg: [0.0, 0.0, 36.18]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1069, 0.2788, 0.0]
  rpy_deg: [-0.01, 0.0, 2.97]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2942, 0.2991, 0.0]
  rpy_deg: [0.0, 0.0, 107.73]
  scale: 1.1
