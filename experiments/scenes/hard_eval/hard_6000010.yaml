format: msdm-scene/1
name: hard_6000010
objects:
- class: gelatin_box
  xyz: [0.0624, 0.3104, 0.0]
  rpy_deg: [0.0, 0.0, 52.58]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2547, 0.2763, 0.0]
  rpy_deg: [0.0, 0.0, 39.53]
  scale: 1.1
- class: chips_can
  xyz: [0.2178, 0.0969, 0.0]
  rpy_deg: [0.0, 0.0, 47.64]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2583, 0.2787, 0.0]
  rpy_deg: [0.0, 0.0, 11.34]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0208, 0.0698, 0.0]
  rpy_deg: [0.0, 0.0, -74.09]
  scale: 0.9
- class: cracker_box
  xyz: [-0.1904, 0.0722, 0.0]
  rpy_deg: [0.0, 0.0, 112.86]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.109, 0.2538, 0.0]
  rpy_deg: [0.0, 0.0, 170.89]
  scale: 0.9
- class: chips_can
  xyz: [0.3012, 0.0767, 0.0]
  rpy_deg: [0.0, 0.0, -151.97]
  scale: 1.0
- class: chips_can
  xyz: [0.1136, 0.1528, 0.0]
  rpy_deg: [0.0, 0.0, 156.23]
  scale: 1.0
- class: sugar_box
  xyz: [0.015, 0.1557, 0.0]
  rpy_deg: [0.0, 0.0, 81.35]
  scale: 0.9
- class: mug
  xyz: [-0.1747, 0.3187, 0.0]
  rpy_deg: [0.0, 0.0, 34.35]
  scale: 1.1
- class: cracker_box
  xyz: [-0.3134, 0.1538, 0.0]
  rpy_deg: [0.0, 0.0, -101.98]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0099, 0.2625, 0.0]
  rpy_deg: [0.0, 0.0, -96.22]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.3219, 0.334, 0.0]
  rpy_deg: [0.0, 0.0, -139.92]
  scale: 0.9
- class: wood_block
  xyz: [0.1271, 0.0698, 0.0]
  rpy_deg: [0.0, 0.0, 96.57]
  scale: 0.9
- class: mug
  xyz: [0.2132, 0.3553, 0.0]
  rpy_deg: [0.0, 0.0, -160.45]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1367, 0.3217, 0.0]
  rpy_deg: [0.0, 0.0, 22.69]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0749, 0.3452, 0.0]
  rpy_deg: [0.0, 0.0, 121.5]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.3209, 0.2568, 0.0]
  rpy_deg: [0.0, 0.0, 34.84]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.363, 0.3405, 0.0]
  rpy_deg: [0.0, 0.0, 65.96]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3395, 0.2428, 0.0]
  rpy_deg: [0.0, 0.0, 1.29]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3019, 0.1533, 0.0]
  rpy_deg: [0.0, 0.0, -113.37]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1566, 0.2496, 0.0]
  rpy_deg: [0.0, 0.0, -69.95]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3289, 0.0436, 0.0]
  rpy_deg: [0.0, 0.0, 104.74]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0901, 0.1625, 0.0]
  rpy_deg: [0.0, 0.0, 75.23]
  scale: 0.9
