format: msdm-scene/1
name: dense_1000092
objects:
- class: sugar_box
  xyz: [-0.0488, 0.314, 0.0]
  rpy_deg: [0.0, 0.0, -109.98]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1918, 0.2133, 0.0]
  rpy_deg: [0.0, 0.0, 83.15]
  scale: 1.1
- class: mug
  xyz: [0.3218, 0.1356, 0.0]
  rpy_deg: [0.0, 0.0, -56.83]
  scale: 1.0
- class: chips_can
  xyz: [-0.0411, 0.0714, 0.0]
  rpy_deg: [0.0, 0.0, 178.89]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1921, 0.2903, 0.0]
  rpy_deg: [0.0, 0.0, 27.14]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0485, 0.0823, 0.0]
  rpy_deg: [0.0, 0.0, -153.8]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1842, 0.0783, 0.0]
  rpy_deg: [0.0, 0.0, 97.6]
  scale: 1.0
- class: sugar_box
  xyz: [0.2364, 0.0903, 0.0]
  rpy_deg: [0.0, 0.0, -59.14]
  scale: 0.9
- class: mug
  xyz: [0.2801, 0.2671, 0.0]
  rpy_deg: [0.0, 0.0, 37.68]
  scale: 0.9
- class: wood_block
  xyz: [-0.2971, 0.3428, 0.0]
  rpy_deg: [0.0, 0.0, -75.65]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1709, 0.1694, 0.0]
  rpy_deg: [0.0, 0.0, 60.27]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0584, 0.2215, 0.0]
  rpy_deg: [0.0, 0.0, 127.59]
  scale: 1.1
- class: pudding_box
  xyz: [0.3356, 0.0391, 0.0]
  rpy_deg: [0.0, 0.0, 96.31]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1911, 0.3183, 0.0]
  rpy_deg: [0.0, 0.0, 66.31]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3026, 0.1799, 0.0]
  rpy_deg: [0.0, 0.0, 104.47]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0308, 0.161, 0.0]
  rpy_deg: [-0.01, 0.0, -152.42]
  scale: 0.9
- class: mug
  xyz: [0.0541, 0.2164, 0.0]
  rpy_deg: [0.0, 0.0, -54.32]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.1299, 0.1204, 0.0]
  rpy_deg: [0.0, 0.0, 152.99]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0929, 0.3277, 0.0]
  rpy_deg: [0.0, 0.0, 8.97]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.3427, 0.3415, 0.0]
  rpy_deg: [0.0, 0.0, -133.76]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3646, 0.2157, 0.0]
  rpy_deg: [0.0, 0.0, -164.72]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3338, 0.0566, 0.0]
  rpy_deg: [0.0, 0.0, 31.91]
  scale: 1.0
- class: chips_can
  xyz: [-0.3461, 0.2418, 0.0]
  rpy_deg: [0.0, 0.0, 155.63]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2093, 0.13, 0.0]
  rpy_deg: [0.01, 0.0, 117.54]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0001, 0.3592, 0.0]
  rpy_deg: [0.0, 0.0, 41.96]
  scale: 1.0
