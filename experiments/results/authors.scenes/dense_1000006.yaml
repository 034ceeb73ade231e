format: msdm-scene/1
name: dense_1000006
objects:
- class: bleach_cleanser
  xyz: [0.2263, 0.2248, 0.0]
  rpy_deg: [0.0, 0.0, -134.29]
  scale: 1.1
- class: windex_bottle
  xyz: [0.0665, 0.3008, 0.0]
  rpy_deg: [0.0, 0.0, 42.03]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0719, 0.0971, 0.0]
  rpy_deg: [0.0, 0.0, -74.33]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3507, 0.3097, 0.0]
  rpy_deg: [0.0, 0.0, 157.79]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.0145, 0.137, 0.0]
  rpy_deg: [0.0, 0.0, -12.96]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2294, 0.1486, 0.0]
  rpy_deg: [0.0, 0.0, -62.25]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1772, 0.2511, 0.0]
  rpy_deg: [0.0, 0.0, 151.59]
  scale: 1.0
- class: chips_can
  xyz: [-0.3435, 0.1969, 0.0]
  rpy_deg: [0.0, 0.0, -175.55]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3153, 0.3199, 0.0]
  rpy_deg: [0.0, 0.0, -84.05]
  scale: 1.0
- class: master_chef_can
  xyz: [0.325, 0.0746, 0.0]
  rpy_deg: [0.0, 0.0, 123.56]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1757, 0.0661, 0.0]
  rpy_deg: [0.0, 0.0, -168.62]
  scale: 0.9
- class: chips_can
  xyz: [-0.3191, 0.0535, 0.0]
  rpy_deg: [0.0, 0.0, -111.88]
  scale: 0.9
- class: mug
  xyz: [-0.06, 0.2808, 0.0]
  rpy_deg: [0.0, 0.0, 30.97]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.0908, 0.083, 0.0]
  rpy_deg: [0.0, 0.0, 13.5]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1879, 0.0951, 0.0]
  rpy_deg: [0.0, 0.0, -9.3]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1371, 0.3342, 0.0]
  rpy_deg: [0.0, 0.0, -65.76]
  scale: 1.1
- class: chips_can
  xyz: [0.2728, 0.3146, 0.0]
  rpy_deg: [0.0, 0.0, -120.41]
  scale: 1.0
- class: pudding_box
  xyz: [0.3284, 0.203, 0.0]
  rpy_deg: [0.0, 0.0, -23.49]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0974, 0.2146, 0.0]
  rpy_deg: [0.0, 0.0, -43.28]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2567, 0.2855, 0.0]
  rpy_deg: [0.0, 0.0, -42.57]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1744, 0.343, 0.0]
  rpy_deg: [0.0, 0.0, 43.49]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1256, 0.1798, 0.0]
  rpy_deg: [0.0, -0.01, -36.35]
  scale: 0.9
