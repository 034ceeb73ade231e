format: msdm-scene/1
name: dense_1000067
objects:
- class: bleach_cleanser
  xyz: [0.2794, 0.2115, 0.0]
  rpy_deg: [0.0, 0.0, 40.91]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0267, 0.1298, 0.0]
  rpy_deg: [0.0, 0.0, 26.2]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1919, 0.0558, 0.0]
  rpy_deg: [0.0, 0.0, -134.33]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0862, 0.3454, 0.0]
  rpy_deg: [0.0, 0.0, -168.31]
  scale: 1.0
- class: pudding_box
  xyz: [0.1388, 0.2238, 0.0]
  rpy_deg: [0.0, 0.0, 38.13]
  scale: 1.1
- class: master_chef_can
  xyz: [0.2156, 0.3037, 0.0]
  rpy_deg: [0.0, 0.0, 155.8]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1737, 0.1904, 0.0]
  rpy_deg: [0.0, 0.0, 139.76]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1041, 0.1226, 0.0]
  rpy_deg: [0.0, 0.0, -23.07]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2032, 0.2641, 0.0]
  rpy_deg: [0.0, 0.0, -29.79]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2799, 0.0676, 0.0]
  rpy_deg: [0.0, 0.0, 113.82]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3281, 0.3166, 0.0]
  rpy_deg: [0.0, 0.0, -57.38]
  scale: 1.1
- class: chips_can
  xyz: [-0.2946, 0.0529, 0.0]
  rpy_deg: [0.0, 0.0, 132.3]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0757, 0.3229, 0.0]
  rpy_deg: [0.0, 0.0, 16.23]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3461, 0.0961, 0.0]
  rpy_deg: [0.0, 0.0, 157.46]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0917, 0.2403, 0.0]
  rpy_deg: [0.0, -0.01, 74.21]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3446, 0.297, 0.0]
  rpy_deg: [0.0, 0.0, -88.48]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2351, 0.1511, 0.0]
  rpy_deg: [0.0, 0.0, 3.71]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0274, 0.2852, 0.0]
  rpy_deg: [0.0, 0.0, 15.17]
  scale: 1.1
- class: pudding_box
  xyz: [0.1231, 0.1097, 0.0]
  rpy_deg: [0.0, 0.0, 140.98]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.033, 0.0516, 0.0]
  rpy_deg: [0.0, 0.0, 118.0]
  scale: 1.0
- class: sugar_box
  xyz: [0.043, 0.2107, 0.0]
  rpy_deg: [0.0, 0.0, 95.56]
  scale: 1.0
- class: sugar_box
  xyz: [0.1213, 0.0287, 0.0]
  rpy_deg: [0.0, 0.0, 90.4]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3373, 0.2047, 0.0]
  rpy_deg: [0.0, 0.0, 156.41]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0091, 0.365, 0.0]
  rpy_deg: [0.0, 0.0, -82.36]
  scale: 1.0
