format: msdm-scene/1
name: dense_1000043
objects:
- class: sugar_box
  xyz: [-0.1898, 0.1169, 0.0]
  rpy_deg: [0.0, 0.0, 14.48]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0197, 0.2011, 0.0]
  rpy_deg: [0.0, 0.0, 157.8]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2182, 0.2565, 0.0]
  rpy_deg: [0.0, 0.0, 92.96]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3051, 0.1899, 0.0]
  rpy_deg: [0.0, 0.0, -94.01]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2072, 0.092, 0.0]
  rpy_deg: [0.0, -0.01, 84.28]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1118, 0.1133, 0.0]
  rpy_deg: [0.0, 0.0, -106.31]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0864, 0.1205, 0.0]
  rpy_deg: [0.0, 0.0, 115.74]
  scale: 1.1
- class: pudding_box
  xyz: [-0.129, 0.2494, 0.0]
  rpy_deg: [0.0, 0.0, -155.29]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0203, 0.3128, 0.0]
  rpy_deg: [0.0, 0.0, 119.42]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.3292, 0.2935, 0.0]
  rpy_deg: [0.0, 0.0, 50.44]
  scale: 0.9
- class: wood_block
  xyz: [-0.2626, 0.066, 0.0]
  rpy_deg: [0.0, 0.0, 147.73]
  scale: 0.9
- class: chips_can
  xyz: [-0.351, 0.082, 0.0]
  rpy_deg: [0.0, 0.0, -165.52]
  scale: 0.9
- class: wood_block
  xyz: [0.3332, 0.2412, 0.0]
  rpy_deg: [0.0, 0.0, 89.54]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.2291, 0.3382, 0.0]
  rpy_deg: [0.0, 0.0, 84.77]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3464, 0.0708, 0.0]
  rpy_deg: [0.0, 0.0, 159.45]
  scale: 0.9
- class: mug
  xyz: [0.1032, 0.3233, 0.0]
  rpy_deg: [0.0, 0.0, 38.64]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0267, 0.0712, 0.0]
  rpy_deg: [0.0, 0.0, -174.37]
  scale: 1.1
- class: sugar_box
  xyz: [0.2917, 0.3301, 0.0]
  rpy_deg: [0.0, 0.0, -174.62]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1146, 0.0432, 0.0]
  rpy_deg: [0.0, 0.0, -82.24]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0772, 0.3621, 0.0]
  rpy_deg: [0.0, 0.0, -74.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1057, 0.2046, 0.0]
  rpy_deg: [0.0, 0.0, -74.44]
  scale: 1.0
- class: mug
  xyz: [-0.2159, 0.252, 0.0]
  rpy_deg: [0.0, 0.0, -70.97]
  scale: 0.9
- class: chips_can
  xyz: [0.2932, 0.1529, 0.0]
  rpy_deg: [0.0, 0.0, -147.98]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2536, 0.0296, 0.0]
  rpy_deg: [0.0, 0.0, -88.32]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2325, 0.3534, 0.0]
  rpy_deg: [0.0, 0.0, 160.85]
  scale: 0.9
