format: msdm-scene/1
name: random_1000049
objects:
- class: sugar_box
  xyz: [-0.326, 0.2353, 0.0]
  rpy_deg: [0.0, 0.0, -39.36]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.0716, 0.0621, 0.0]
  rpy_deg: [0.0, 0.0, -146.52]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0757, 0.2341, 0.0]
  rpy_deg: [0.0, 0.0, -6.91]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0325, 0.1049, 0.0]
  rpy_deg: [0.0, 0.0, -123.81]
  scale: 1.0
- class: chips_can
  xyz: [-0.1755, 0.3304, 0.0]
  rpy_deg: [0.0, 0.0, 17.6]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2776, 0.1463, 0.025]
  rpy_deg: [148.4, 89.99, -41.71]
  scale: 1.0
- class: wood_block
  xyz: [0.3225, 0.2921, 0.0]
  rpy_deg: [0.0, 0.0, 73.26]
  scale: 1.0
- class: wood_block
  xyz: [-0.2591, 0.1371, 0.0]
  rpy_deg: [0.0, 0.0, -36.33]
  scale: 1.0
