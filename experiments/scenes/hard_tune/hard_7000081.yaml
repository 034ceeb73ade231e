format: msdm-scene/1
name: hard_7000081
objects:
- class: chips_can
  xyz: [-0.0255, 0.1432, 0.0]
  rpy_deg: [0.0, 0.0, -84.89]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0644, 0.295, 0.0]
  rpy_deg: [0.0, 0.0, -147.68]
  scale: 1.0
- class: mug
  xyz: [0.3181, 0.2894, 0.0]
  rpy_deg: [0.0, 0.0, -32.23]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.137, 0.2298, 0.0]
  rpy_deg: [0.0, 0.0, 11.72]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2512, 0.2932, 0.0]
  rpy_deg: [0.0, 0.0, 129.94]
  scale: 0.9
- class: mug
  xyz: [0.0819, 0.3481, 0.0]
  rpy_deg: [0.0, 0.0, 11.06]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1989, 0.1226, 0.0]
  rpy_deg: [0.0, 0.0, -129.36]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1967, 0.0668, 0.0]
  rpy_deg: [0.0, 0.0, 103.66]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2121, 0.2622, 0.0]
  rpy_deg: [0.0, 0.0, 145.09]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3316, 0.2816, 0.0]
  rpy_deg: [0.0, 0.0, -142.93]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0542, 0.2627, 0.0]
  rpy_deg: [0.0, 0.0, 48.05]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1544, 0.3126, 0.0]
  rpy_deg: [0.0, 0.01, 143.98]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0768, 0.0776, 0.0]
  rpy_deg: [0.0, 0.0, 152.07]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2739, 0.1488, 0.0]
  rpy_deg: [0.0, 0.0, -85.2]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1407, 0.3442, 0.0]
  rpy_deg: [0.0, 0.0, 167.0]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0202, 0.3442, 0.0]
  rpy_deg: [0.0, 0.0, -14.63]
  scale: 0.9
- class: chips_can
  xyz: [0.1697, 0.0531, 0.0]
  rpy_deg: [0.0, 0.0, 5.25]
  scale: 1.0
- class: wood_block
  xyz: [0.3227, 0.0873, 0.0]
  rpy_deg: [0.0, 0.0, 59.13]
  scale: 0.9
- class: wood_block
  xyz: [-0.1515, 0.1543, 0.0]
  rpy_deg: [0.0, 0.0, 99.21]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2119, 0.2441, 0.0]
  rpy_deg: [0.0, 0.0, -56.48]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3156, 0.3423, 0.0]
  rpy_deg: [0.0, -0.01, 49.45]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0461, 0.0655, 0.0]
  rpy_deg: [0.0, 0.0, -74.83]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3422, 0.1209, 0.0]
  rpy_deg: [0.0, 0.0, 18.84]
  scale: 1.1
- class: sugar_box
  xyz: [0.3375, 0.1715, 0.0]
  rpy_deg: [0.0, 0.0, 96.59]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3658, 0.2434, 0.0]
  rpy_deg: [0.0, 0.0, -173.01]
  scale: 0.9
