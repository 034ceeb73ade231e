format: msdm-scene/1
name: hard_6000152
objects:
- class: pudding_box
  xyz: [0.2282, 0.2906, 0.0]
  rpy_deg: [0.0, 0.0, 17.17]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.122, 0.1366, 0.0]
  rpy_deg: [0.0, 0.0, -68.27]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1536, 0.3462, 0.0]
  rpy_deg: [0.0, 0.0, -170.15]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2859, 0.1355, 0.0]
  rpy_deg: [0.0, 0.0, -101.65]
  scale: 0.9
- class: chips_can
  xyz: [-0.3293, 0.0389, 0.0]
  rpy_deg: [0.0, 0.0, -42.27]
  scale: 0.9
- class: mug
  xyz: [0.3479, 0.3283, 0.0]
  rpy_deg: [0.0, 0.0, -114.46]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0349, 0.1578, 0.0]
  rpy_deg: [0.0, 0.0, -87.62]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3238, 0.2625, 0.0]
  rpy_deg: [0.0, 0.0, 33.74]
  scale: 1.0
- class: mug
  xyz: [0.0802, 0.3161, 0.0]
  rpy_deg: [0.0, 0.0, 10.37]
  scale: 1.0
- class: cracker_box
  xyz: [0.2831, 0.0961, 0.0]
  rpy_deg: [0.0, 0.0, -145.81]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2579, 0.3147, 0.0]
  rpy_deg: [0.0, 0.0, -24.67]
  scale: 1.1
- class: wood_block
  xyz: [-0.1871, 0.1125, 0.0]
  rpy_deg: [0.0, 0.0, 110.07]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0772, 0.2924, 0.0]
  rpy_deg: [0.0, 0.0, -40.77]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0118, 0.2324, 0.0]
  rpy_deg: [0.0, 0.0, 77.79]
  scale: 0.9
- class: sugar_box
  xyz: [0.1886, 0.0619, 0.0]
  rpy_deg: [0.0, 0.0, -160.48]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0841, 0.0638, 0.0]
  rpy_deg: [0.0, 0.0, 87.82]
  scale: 0.9
- class: chips_can
  xyz: [-0.2445, 0.04, 0.0]
  rpy_deg: [0.0, 0.0, -179.84]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1612, 0.2701, 0.0]
  rpy_deg: [0.0, 0.0, 64.8]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1642, 0.2654, 0.0]
  rpy_deg: [0.0, 0.0, -16.74]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0815, 0.2358, 0.0]
  rpy_deg: [0.0, 0.0, 169.98]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3412, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, 139.28]
  scale: 1.1
- class: chips_can
  xyz: [0.0338, 0.0594, 0.0]
  rpy_deg: [0.0, 0.0, -22.14]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0121, 0.3489, 0.0]
  rpy_deg: [0.0, 0.0, -169.73]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2726, 0.3317, 0.0]
  rpy_deg: [0.0, 0.0, 160.16]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3204, 0.2401, 0.0]
  rpy_deg: [0.0, 0.0, -41.02]
  scale: 0.9
