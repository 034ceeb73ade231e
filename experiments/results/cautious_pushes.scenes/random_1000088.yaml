format: msdm-scene/1
name: random_1000088
objects:
- class: sugar_box
  xyz: [0.142, 0.2126, 0.0]
  rpy_deg: [0.0, 0.0, 60.03]
  scale: 1.0
- class: mug
  xyz: [-0.2617, 0.2814, 0.0]
  rpy_deg: [0.0, 0.0, 19.51]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0994, 0.1151, 0.0]
  rpy_deg: [0.0, 0.0, 72.55]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1431, 0.3147, 0.0]
  rpy_deg: [0.0, 0.0, -135.26]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1726, 0.1678, 0.0]
  rpy_deg: [0.0, 0.0, 173.87]
  scale: 0.9
- class: pudding_box
  xyz: [0.3187, 0.2456, 0.0]
  rpy_deg: [0.0, 0.0, 13.36]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3306, 0.0585, 0.0]
  rpy_deg: [0.0, 0.0, -40.33]
  scale: 1.0
