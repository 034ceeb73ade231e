format: msdm-scene/1
name: dense_1000071
objects:
- class: gelatin_box
  xyz: [0.2665, 0.3519, 0.0]
  rpy_deg: [0.0, 0.0, -140.27]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0873, 0.3198, 0.0]
  rpy_deg: [0.0, 0.0, 126.78]
  scale: 1.1
- class: wood_block
  xyz: [0.1687, 0.1712, 0.0]
  rpy_deg: [0.0, 0.0, 177.96]
  scale: 0.9
- class: wood_block
  xyz: [-0.3065, 0.1575, 0.0]
  rpy_deg: [0.0, 0.0, 166.59]
  scale: 1.0
- class: sugar_box
  xyz: [-0.1887, 0.1297, 0.0]
  rpy_deg: [0.0, 0.0, 39.43]
  scale: 1.0
- class: cracker_box
  xyz: [0.2955, 0.0573, 0.0]
  rpy_deg: [0.0, 0.0, 84.53]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0323, 0.2824, 0.0]
  rpy_deg: [0.0, 0.0, 38.64]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1367, 0.328, 0.0]
  rpy_deg: [0.0, 0.0, 90.35]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2059, 0.2816, 0.0]
  rpy_deg: [0.0, 0.0, 60.6]
  scale: 1.0
- class: mug
  xyz: [0.0382, 0.2168, 0.0]
  rpy_deg: [0.0, 0.0, -114.43]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3317, 0.0578, 0.0]
  rpy_deg: [0.0, 0.01, 128.93]
  scale: 1.1
- class: windex_bottle
  xyz: [0.3352, 0.2688, 0.0]
  rpy_deg: [0.0, 0.0, 124.17]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0758, 0.0506, 0.0]
  rpy_deg: [0.0, 0.0, -174.24]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0428, 0.0921, 0.0]
  rpy_deg: [0.0, 0.0, -33.09]
  scale: 1.1
- class: cracker_box
  xyz: [0.3163, 0.1754, 0.0]
  rpy_deg: [0.0, 0.0, -70.77]
  scale: 0.9
- class: mug
  xyz: [0.1551, 0.0461, 0.0]
  rpy_deg: [0.0, 0.0, -170.57]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3007, 0.2976, 0.0]
  rpy_deg: [0.0, 0.0, -36.1]
  scale: 1.0
- class: mug
  xyz: [-0.0941, 0.1529, 0.0]
  rpy_deg: [0.0, 0.0, 52.95]
  scale: 1.1
- class: pudding_box
  xyz: [0.0486, 0.3178, 0.0]
  rpy_deg: [0.0, 0.0, 16.98]
  scale: 1.0
- class: mug
  xyz: [-0.225, 0.066, 0.0]
  rpy_deg: [0.0, 0.0, -120.78]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3458, 0.3563, 0.0]
  rpy_deg: [0.0, 0.0, -171.15]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.22, 0.2504, 0.0]
  rpy_deg: [0.0, 0.0, 13.15]
  scale: 1.0
