format: msdm-scene/1
name: dense_1000089
objects:
- class: cracker_box
  xyz: [0.1116, 0.1223, 0.0]
  rpy_deg: [0.0, 0.0, 100.72]
  scale: 1.0
- class: chips_can
  xyz: [-0.0421, 0.0592, 0.0]
  rpy_deg: [0.0, 0.0, -32.96]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2086, 0.1091, 0.0]
  rpy_deg: [0.0, 0.0, 83.48]
  scale: 1.1
- class: master_chef_can
  xyz: [0.0141, 0.3097, 0.0]
  rpy_deg: [0.0, 0.0, -34.29]
  scale: 1.1
- class: wood_block
  xyz: [0.1187, 0.3427, 0.0]
  rpy_deg: [0.0, 0.0, 170.33]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.3201, 0.0873, 0.0]
  rpy_deg: [0.0, 0.0, -145.6]
  scale: 1.0
- class: sugar_box
  xyz: [0.2528, 0.1367, 0.0]
  rpy_deg: [0.0, 0.0, 119.76]
  scale: 1.0
- class: sugar_box
  xyz: [0.1773, 0.2049, 0.0]
  rpy_deg: [0.0, 0.0, -102.65]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2481, 0.2574, 0.0]
  rpy_deg: [0.0, 0.0, -164.57]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2508, 0.2963, 0.0]
  rpy_deg: [0.0, 0.0, 14.94]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1286, 0.3173, 0.0]
  rpy_deg: [0.0, 0.0, 163.97]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.0838, 0.2028, 0.0]
  rpy_deg: [0.0, 0.0, -142.82]
  scale: 0.9
- class: pudding_box
  xyz: [0.3385, 0.2354, 0.0]
  rpy_deg: [0.0, 0.0, 175.47]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3246, 0.0726, 0.0]
  rpy_deg: [0.0, 0.0, -93.76]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3549, 0.219, 0.0]
  rpy_deg: [0.0, 0.0, -8.92]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0804, 0.2283, 0.0]
  rpy_deg: [0.0, 0.0, -21.58]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3075, 0.3714, 0.0]
  rpy_deg: [0.0, 0.0, -86.39]
  scale: 1.1
- class: wood_block
  xyz: [-0.1751, 0.1866, 0.0]
  rpy_deg: [0.0, 0.0, 46.15]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1987, 0.0488, 0.0]
  rpy_deg: [0.0, 0.0, 26.39]
  scale: 1.0
