format: msdm-scene/1
name: dense_1000004
objects:
- class: sugar_box
  xyz: [-0.2539, 0.2121, 0.0]
  rpy_deg: [0.0, 0.0, 149.96]
  scale: 1.1
- class: chips_can
  xyz: [0.085, 0.1951, 0.0]
  rpy_deg: [0.0, 0.0, 13.72]
  scale: 1.0
- class: chips_can
  xyz: [0.1941, 0.2181, 0.0]
  rpy_deg: [0.0, 0.0, -81.8]
  scale: 1.0
- class: windex_bottle
  xyz: [0.2488, 0.0612, 0.0]
  rpy_deg: [0.0, 0.0, 86.85]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0637, 0.1914, 0.0]
  rpy_deg: [0.0, 0.0, -146.76]
  scale: 1.0
- class: cracker_box
  xyz: [0.1053, 0.089, 0.0]
  rpy_deg: [0.0, 0.0, -34.74]
  scale: 0.9
- class: sugar_box
  xyz: [0.343, 0.279, 0.0]
  rpy_deg: [0.0, 0.0, 83.56]
  scale: 0.9
- class: chips_can
  xyz: [0.3432, 0.0474, 0.0]
  rpy_deg: [0.0, 0.0, 41.96]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1962, 0.3089, 0.0]
  rpy_deg: [0.0, 0.0, 125.14]
  scale: 1.1
- class: wood_block
  xyz: [-0.3208, 0.2808, 0.0]
  rpy_deg: [0.0, 0.0, -154.78]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1856, 0.0854, 0.0]
  rpy_deg: [0.0, 0.0, -18.56]
  scale: 1.1
- class: sugar_box
  xyz: [0.1445, 0.3183, 0.0]
  rpy_deg: [0.0, 0.0, 159.08]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3412, 0.0643, 0.0]
  rpy_deg: [0.0, 0.0, 33.48]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3339, 0.1617, 0.0]
  rpy_deg: [0.0, 0.0, -157.66]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1163, 0.278, 0.0]
  rpy_deg: [0.0, 0.0, 131.63]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3137, 0.3461, 0.0]
  rpy_deg: [0.0, 0.0, -75.98]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0348, 0.3344, 0.0]
  rpy_deg: [0.0, 0.0, -48.52]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0286, 0.0441, 0.0]
  rpy_deg: [0.0, 0.0, 60.48]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2103, 0.3167, 0.0]
  rpy_deg: [0.0, 0.0, 148.78]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2595, 0.1443, 0.0]
  rpy_deg: [0.0, 0.0, 152.39]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1675, 0.1984, 0.0]
  rpy_deg: [0.0, 0.0, -158.23]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0223, 0.1074, 0.0]
  rpy_deg: [0.0, 0.0, 134.12]
  scale: 1.1
- class: mug
  xyz: [-0.2754, 0.1208, 0.0]
  rpy_deg: [0.0, 0.0, 167.74]
  scale: 0.9
- class: pudding_box
  xyz: [0.0312, 0.26, 0.0]
  rpy_deg: [0.0, 0.01, 144.27]
  scale: 1.0
