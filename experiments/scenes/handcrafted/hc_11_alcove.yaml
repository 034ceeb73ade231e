format: msdm-scene/1
name: hc_11_alcove
objects:
- class: mug
  xyz: [-0.1019, 0.3536, 0.0]
  rpy_deg: [0.0, 0.0, 135.77]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2074, 0.2672, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0984, 0.2672, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0071, 0.2597, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1978, 0.3635, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: wood_block
  xyz: [-0.0126, 0.3535, 0.0]
  rpy_deg: [0.0, 0.0, 0.0]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1199, 0.299, 0.0]
  rpy_deg: [0.0, 0.0, 165.5]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2433, 0.0622, 0.0]
  rpy_deg: [0.0, 0.0, 83.95]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2834, 0.0526, 0.0]
  rpy_deg: [0.0, 0.0, 165.31]
  scale: 1.0
- class: pudding_box
  xyz: [0.2188, 0.3385, 0.0]
  rpy_deg: [0.0, 0.0, 58.03]
  scale: 1.0
