format: msdm-scene/1
name: dense_1000058
objects:
- class: gelatin_box
  xyz: [0.2608, 0.2931, 0.0]
  rpy_deg: [0.0, 0.0, -157.15]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2282, 0.0679, 0.0]
  rpy_deg: [0.0, 0.0, 58.66]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0002, 0.2869, 0.0]
  rpy_deg: [0.0, 0.0, -78.82]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1252, 0.1141, 0.0]
  rpy_deg: [0.0, 0.0, 144.6]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.0825, 0.1137, 0.0]
  rpy_deg: [0.0, 0.0, 112.63]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1171, 0.2939, 0.0]
  rpy_deg: [0.0, 0.0, 169.16]
  scale: 0.9
- class: mug
  xyz: [0.3251, 0.2998, 0.0]
  rpy_deg: [0.0, 0.0, -107.29]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3191, 0.1622, 0.0]
  rpy_deg: [0.0, 0.0, 52.44]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0119, 0.0959, 0.0]
  rpy_deg: [0.0, 0.0, -147.81]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2531, 0.1537, 0.0]
  rpy_deg: [0.0, 0.0, -156.31]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1881, 0.0716, 0.0]
  rpy_deg: [0.0, 0.0, -71.4]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3176, 0.3335, 0.0]
  rpy_deg: [0.0, 0.0, -62.37]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1765, 0.2716, 0.0]
  rpy_deg: [0.0, 0.0, 157.64]
  scale: 1.1
- class: mug
  xyz: [0.3258, 0.0725, 0.0]
  rpy_deg: [0.0, 0.0, 162.3]
  scale: 1.1
- class: sugar_box
  xyz: [0.0432, 0.1824, 0.0]
  rpy_deg: [0.0, 0.01, -81.36]
  scale: 0.9
- class: mug
  xyz: [-0.0787, 0.196, 0.0]
  rpy_deg: [0.0, 0.0, 117.72]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1843, 0.2315, 0.0]
  rpy_deg: [0.0, 0.0, 140.82]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.2068, 0.1715, 0.0]
  rpy_deg: [0.0, 0.0, 155.87]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0441, 0.3532, 0.0]
  rpy_deg: [0.0, 0.0, -148.49]
  scale: 0.9
- class: chips_can
  xyz: [-0.2836, 0.2595, 0.0]
  rpy_deg: [0.0, 0.0, 54.86]
  scale: 0.9
- class: mug
  xyz: [0.3187, 0.1893, 0.0]
  rpy_deg: [0.0, 0.0, 80.75]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.2517, 0.36, 0.0]
  rpy_deg: [0.0, 0.01, 104.07]
  scale: 0.9
- class: chips_can
  xyz: [-0.3401, 0.0464, 0.0]
  rpy_deg: [0.0, 0.0, -164.84]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0258, 0.0644, 0.0]
  rpy_deg: [0.0, 0.0, 127.31]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0855, 0.3591, 0.0]
  rpy_deg: [0.0, 0.0, 90.99]
  scale: 1.0
