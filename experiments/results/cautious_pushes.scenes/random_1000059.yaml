format: msdm-scene/1
name: random_1000059
objects:
- class: bleach_cleanser
  xyz: [-0.0248, 0.2334, 0.0]
  rpy_deg: [0.0, 0.0, 28.33]
  scale: 0.9
- class: mug
  xyz: [0.1717, 0.1375, 0.0]
  rpy_deg: [0.0, 0.0, -104.46]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.2439, 0.186, 0.0]
  rpy_deg: [0.0, 0.0, 0.77]
  scale: 1.0
- class: sugar_box
  xyz: [-0.0761, 0.1273, 0.0]
  rpy_deg: [0.0, 0.0, 136.62]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2999, 0.0456, 0.0]
  rpy_deg: [0.0, 0.0, 33.96]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1676, 0.2673, 0.0]
  rpy_deg: [0.0, 0.0, 54.39]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1645, 0.2926, 0.0]
  rpy_deg: [0.0, 0.0, 11.92]
  scale: 1.0
