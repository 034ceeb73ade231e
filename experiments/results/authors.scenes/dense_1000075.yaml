format: msdm-scene/1
name: dense_1000075
objects:
- class: sugar_box
  xyz: [0.2948, 0.323, 0.0]
  rpy_deg: [0.0, 0.0, 143.41]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2842, 0.2617, 0.0]
  rpy_deg: [0.0, 0.0, -113.9]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.071, 0.306, 0.0]
  rpy_deg: [0.0, 0.0, 72.28]
  scale: 0.9
- class: sugar_box
  xyz: [0.1454, 0.1439, 0.0]
  rpy_deg: [0.0, 0.0, 75.1]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1488, 0.1898, 0.0]
  rpy_deg: [0.0, 0.0, -101.3]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3053, 0.1925, 0.0]
  rpy_deg: [0.0, 0.0, -144.28]
  scale: 1.1
- class: sugar_box
  xyz: [0.042, 0.0531, 0.0]
  rpy_deg: [0.0, 0.0, 23.23]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0326, 0.196, 0.0]
  rpy_deg: [0.0, 0.0, 149.58]
  scale: 1.1
- class: mug
  xyz: [-0.2209, 0.0839, 0.0]
  rpy_deg: [0.0, 0.0, -2.95]
  scale: 1.1
- class: wood_block
  xyz: [-0.3328, 0.0945, 0.0]
  rpy_deg: [0.0, 0.0, 109.02]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2388, 0.3247, 0.0]
  rpy_deg: [0.0, 0.01, -109.03]
  scale: 0.9
- class: cracker_box
  xyz: [0.1365, 0.273, 0.0]
  rpy_deg: [0.0, 0.0, -63.93]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.269, 0.0834, 0.0]
  rpy_deg: [0.0, 0.0, 155.06]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0652, 0.0764, 0.0]
  rpy_deg: [0.0, 0.0, -24.44]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2152, 0.2098, 0.0]
  rpy_deg: [0.0, 0.0, 150.34]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0522, 0.337, 0.0]
  rpy_deg: [0.0, 0.0, 60.32]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0956, 0.0494, 0.0]
  rpy_deg: [0.0, 0.0, 32.56]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3114, 0.1877, 0.0]
  rpy_deg: [0.0, 0.0, 106.56]
  scale: 1.0
- class: gelatin_box
  xyz: [0.3381, 0.2955, 0.0]
  rpy_deg: [0.0, 0.0, 157.41]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.0327, 0.1514, 0.0]
  rpy_deg: [0.0, 0.0, 133.81]
  scale: 0.9
- class: mug
  xyz: [0.339, 0.0545, 0.0]
  rpy_deg: [0.0, 0.0, 21.1]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3433, 0.3187, 0.0]
  rpy_deg: [0.0, 0.0, -39.22]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1511, 0.3522, 0.0]
  rpy_deg: [0.0, 0.0, 14.66]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1558, 0.0612, 0.0]
  rpy_deg: [0.0, 0.0, 29.77]
  scale: 1.1
