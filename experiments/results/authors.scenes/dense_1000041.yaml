format: msdm-scene/1
name: dense_1000041
objects:
- class: windex_bottle
  xyz: [0.1425, 0.146, 0.0]
  rpy_deg: [0.0, 0.0, -177.35]
  scale: 1.1
- class: wood_block
  xyz: [-0.254, 0.0943, 0.0]
  rpy_deg: [0.0, 0.0, -154.82]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.126, 0.2134, 0.0]
  rpy_deg: [0.0, 0.0, -92.95]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0478, 0.0439, 0.0]
  rpy_deg: [0.0, 0.0, -124.6]
  scale: 0.9
- class: pudding_box
  xyz: [0.1165, 0.2723, 0.0]
  rpy_deg: [0.0, 0.0, -138.58]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2603, 0.3671, 0.0]
  rpy_deg: [0.0, -0.01, -84.99]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0857, 0.3228, 0.0]
  rpy_deg: [0.0, 0.0, 106.56]
  scale: 1.0
- class: pudding_box
  xyz: [0.1921, 0.3096, 0.0]
  rpy_deg: [0.0, 0.0, 74.35]
  scale: 0.9
- class: chips_can
  xyz: [-0.3453, 0.2939, 0.0]
  rpy_deg: [0.0, 0.0, 28.28]
  scale: 1.0
- class: wood_block
  xyz: [-0.0011, 0.2636, 0.0]
  rpy_deg: [0.0, 0.0, -13.72]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2652, 0.2761, 0.0]
  rpy_deg: [0.0, 0.0, -27.05]
  scale: 1.0
- class: wood_block
  xyz: [0.0186, 0.1056, 0.0]
  rpy_deg: [0.0, 0.0, 158.97]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1273, 0.1149, 0.0]
  rpy_deg: [0.0, 0.0, 29.05]
  scale: 0.9
- class: wood_block
  xyz: [-0.3307, 0.1767, 0.0]
  rpy_deg: [0.0, 0.0, -167.58]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2604, 0.1058, 0.0]
  rpy_deg: [-0.01, 0.0, -43.45]
  scale: 1.0
- class: wood_block
  xyz: [0.3217, 0.0501, 0.0]
  rpy_deg: [0.0, 0.0, -176.83]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3588, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, 169.38]
  scale: 1.0
- class: cracker_box
  xyz: [0.2928, 0.196, 0.0]
  rpy_deg: [0.0, 0.0, -64.36]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2695, 0.2498, 0.0]
  rpy_deg: [0.0, 0.0, -60.29]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2339, 0.1891, 0.0]
  rpy_deg: [0.0, 0.0, 125.73]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1962, 0.0454, 0.0]
  rpy_deg: [0.0, 0.0, -121.43]
  scale: 1.1
- class: chips_can
  xyz: [-0.0626, 0.1752, 0.0]
  rpy_deg: [0.0, 0.0, -119.69]
  scale: 0.9
- class: sugar_box
  xyz: [0.0476, 0.3467, 0.0]
  rpy_deg: [0.0, 0.0, 138.56]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1824, 0.3231, 0.0]
  rpy_deg: [0.0, 0.0, -128.36]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3262, 0.364, 0.0]
  rpy_deg: [0.0, 0.01, -120.65]
  scale: 0.9
