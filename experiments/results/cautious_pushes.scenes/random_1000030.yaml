format: msdm-scene/1
name: random_1000030
objects:
- class: master_chef_can
  xyz: [-0.1331, 0.348, 0.0]
  rpy_deg: [0.0, 0.0, -87.2]
  scale: 0.9
- class: windex_bottle
  xyz: [0.2617, 0.1545, 0.0]
  rpy_deg: [0.0, 0.0, -171.7]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2514, 0.3174, 0.0]
  rpy_deg: [0.0, 0.0, -36.1]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.0249, 0.0787, 0.0]
  rpy_deg: [0.0, 0.0, -94.53]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2859, 0.2231, 0.0]
  rpy_deg: [0.0, 0.0, -86.44]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1374, 0.1487, 0.0]
  rpy_deg: [0.0, 0.0, -161.8]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2385, 0.2534, 0.0]
  rpy_deg: [0.0, 0.0, -152.81]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.027, 0.2188, 0.0]
  rpy_deg: [0.0, 0.0, -47.67]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2473, 0.1486, 0.0]
  rpy_deg: [0.0, 0.0, 70.66]
  scale: 0.9
