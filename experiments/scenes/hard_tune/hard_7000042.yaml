format: msdm-scene/1
name: hard_7000042
objects:
- class: pudding_box
  xyz: [0.084, 0.288, 0.0]
  rpy_deg: [0.0, 0.0, 107.49]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1677, 0.0617, 0.0]
  rpy_deg: [0.0, 0.0, 86.0]
  scale: 1.0
- class: cracker_box
  xyz: [0.1186, 0.1139, 0.0]
  rpy_deg: [0.0, 0.0, 68.58]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0766, 0.1256, 0.0]
  rpy_deg: [0.0, 0.0, -107.19]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2497, 0.3061, 0.0]
  rpy_deg: [0.0, 0.0, 77.26]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3012, 0.1205, 0.0]
  rpy_deg: [0.0, 0.0, 141.41]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.164, 0.2674, 0.0]
  rpy_deg: [0.0, 0.0, 168.83]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2958, 0.1588, 0.0]
  rpy_deg: [0.0, 0.0, 79.81]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.305, 0.044, 0.0]
  rpy_deg: [0.0, 0.0, -91.36]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.0899, 0.3202, 0.0]
  rpy_deg: [0.0, 0.0, -143.38]
  scale: 1.0
- class: sugar_box
  xyz: [0.0254, 0.0644, 0.0]
  rpy_deg: [0.0, 0.0, 147.48]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3244, 0.279, 0.0]
  rpy_deg: [0.0, 0.0, -142.49]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2775, 0.3352, 0.0]
  rpy_deg: [0.0, 0.0, 60.45]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3523, 0.3433, 0.0]
  rpy_deg: [-0.01, 0.0, -138.26]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3402, 0.2561, 0.0]
  rpy_deg: [0.0, 0.0, 14.13]
  scale: 1.0
- class: pudding_box
  xyz: [0.195, 0.2525, 0.0]
  rpy_deg: [0.0, 0.0, -126.54]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0895, 0.3573, 0.0]
  rpy_deg: [0.0, 0.0, 76.88]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.023, 0.3465, 0.0]
  rpy_deg: [0.0, 0.0, -59.71]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0184, 0.2661, 0.0]
  rpy_deg: [0.0, 0.0, -36.71]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2369, 0.27, 0.0]
  rpy_deg: [0.0, 0.0, 148.41]
  scale: 1.0
- class: chips_can
  xyz: [0.3562, 0.0523, 0.0]
  rpy_deg: [0.0, 0.0, -148.88]
  scale: 0.9
- class: sugar_box
  xyz: [0.2568, 0.0511, 0.0]
  rpy_deg: [0.0, 0.0, 56.27]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3551, 0.3616, 0.0]
  rpy_deg: [0.0, 0.0, 134.63]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0658, 0.2375, 0.0]
  rpy_deg: [0.0, 0.0, -94.98]
  scale: 1.0
- class: chips_can
  xyz: [0.205, 0.1556, 0.0]
  rpy_deg: [0.0, 0.0, -7.32]
  scale: 0.9
