format: msdm-scene/1
name: random_1000075
objects:
- class: sugar_box
  xyz: [0.2913, 0.3191, 0.0]
  rpy_deg: [0.0, 0.0, 143.41]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1298, 0.264, 0.025]
  rpy_deg: [-158.53, 89.99, -85.68]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2374, 0.2609, 0.0]
  rpy_deg: [0.0, 0.0, 124.18]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1565, 0.1884, 0.0]
  rpy_deg: [0.0, 0.0, -101.3]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1882, 0.2202, 0.0275]
  rpy_deg: [-143.26, 90.0, 107.09]
  scale: 1.1
- class: mug
  xyz: [-0.0118, 0.0886, 0.0]
  rpy_deg: [0.0, 0.0, 160.89]
  scale: 0.9
- class: mug
  xyz: [-0.3445, 0.1352, 0.0]
  rpy_deg: [0.0, 0.0, 20.79]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0445, 0.1976, 0.0]
  rpy_deg: [0.0, 0.0, 108.3]
  scale: 0.9
- class: wood_block
  xyz: [-0.2084, 0.0947, 0.0]
  rpy_deg: [0.0, 0.0, -60.27]
  scale: 1.0
- class: wood_block
  xyz: [0.2896, 0.2048, 0.0]
  rpy_deg: [0.0, 0.0, 15.88]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3388, 0.0686, 0.0]
  rpy_deg: [0.0, -0.01, -85.0]
  scale: 1.1
- class: pudding_box
  xyz: [0.2628, 0.082, 0.0]
  rpy_deg: [0.0, -0.01, -125.29]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0755, 0.3045, 0.0]
  rpy_deg: [0.0, 0.0, -131.06]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0589, 0.2017, 0.0]
  rpy_deg: [0.0, 0.0, 170.58]
  scale: 0.9
