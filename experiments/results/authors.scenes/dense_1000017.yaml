format: msdm-scene/1
name: dense_1000017
objects:
- class: mug
  xyz: [-0.3391, 0.1591, 0.0]
  rpy_deg: [0.0, 0.0, 95.16]
  scale: 1.0
- class: chips_can
  xyz: [0.2285, 0.0627, 0.0]
  rpy_deg: [0.0, 0.0, 151.73]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1945, 0.1804, 0.0]
  rpy_deg: [0.0, 0.0, -96.88]
  scale: 1.0
- class: mug
  xyz: [-0.102, 0.2053, 0.0]
  rpy_deg: [0.0, 0.0, 131.61]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.207, 0.286, 0.0]
  rpy_deg: [0.0, 0.01, -80.84]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0256, 0.3319, 0.0]
  rpy_deg: [0.0, 0.0, 126.26]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1831, 0.1333, 0.0]
  rpy_deg: [0.0, 0.0, -15.26]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1114, 0.0817, 0.0]
  rpy_deg: [0.0, 0.0, 85.9]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0072, 0.0644, 0.0]
  rpy_deg: [0.0, 0.0, -24.18]
  scale: 1.0
- class: pudding_box
  xyz: [0.0645, 0.3191, 0.0]
  rpy_deg: [0.0, 0.0, -8.64]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2888, 0.2892, 0.0]
  rpy_deg: [0.0, 0.0, -38.18]
  scale: 0.9
- class: master_chef_can
  xyz: [0.3083, 0.1774, 0.0]
  rpy_deg: [0.0, 0.0, -53.15]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0359, 0.1773, 0.0]
  rpy_deg: [0.0, 0.0, 177.74]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1923, 0.2698, 0.0]
  rpy_deg: [0.0, 0.0, -66.87]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3184, 0.325, 0.0]
  rpy_deg: [0.0, 0.0, 120.66]
  scale: 0.9
- class: chips_can
  xyz: [0.1715, 0.357, 0.0]
  rpy_deg: [0.0, 0.0, -109.77]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2655, 0.0667, 0.0]
  rpy_deg: [0.0, 0.01, -48.95]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1146, 0.2261, 0.0]
  rpy_deg: [0.0, 0.0, -17.98]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3425, 0.3314, 0.0]
  rpy_deg: [0.0, 0.0, 159.41]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1068, 0.0581, 0.0]
  rpy_deg: [0.0, 0.0, -62.78]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1187, 0.3135, 0.0]
  rpy_deg: [0.0, 0.0, -157.3]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0501, 0.1381, 0.0]
  rpy_deg: [0.0, 0.0, 154.91]
  scale: 0.9
