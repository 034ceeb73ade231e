format: msdm-scene/1
name: dense_1000076
objects:
- class: tomato_soup_can
  xyz: [0.307, 0.0751, 0.0]
  rpy_deg: [0.0, 0.0, -134.98]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1895, 0.3063, 0.0]
  rpy_deg: [0.0, 0.0, 26.84]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0447, 0.0964, 0.0]
  rpy_deg: [0.0, 0.0, -127.87]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1365, 0.247, 0.0]
  rpy_deg: [0.0, 0.0, -139.08]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.248, 0.1885, 0.0]
  rpy_deg: [0.0, 0.0, -172.55]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2084, 0.1409, 0.0]
  rpy_deg: [0.0, 0.0, -46.72]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.0965, 0.324, 0.0]
  rpy_deg: [0.0, 0.0, -166.49]
  scale: 1.1
- class: windex_bottle
  xyz: [0.2943, 0.2401, 0.0]
  rpy_deg: [0.0, 0.0, -41.15]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.067, 0.2897, 0.0]
  rpy_deg: [0.0, 0.0, 154.59]
  scale: 1.1
- class: sugar_box
  xyz: [0.1038, 0.1917, 0.0]
  rpy_deg: [0.0, 0.0, -32.52]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1438, 0.0317, 0.0]
  rpy_deg: [0.0, 0.0, -84.81]
  scale: 0.9
- class: wood_block
  xyz: [-0.2729, 0.317, 0.0]
  rpy_deg: [0.0, 0.0, -61.02]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1148, 0.078, 0.0]
  rpy_deg: [0.0, 0.0, -39.08]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0185, 0.2398, 0.0]
  rpy_deg: [0.01, 0.0, 164.94]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3449, 0.1642, 0.0]
  rpy_deg: [0.0, 0.0, 161.78]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1547, 0.1324, 0.0]
  rpy_deg: [0.0, 0.0, -177.57]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3082, 0.1062, 0.0]
  rpy_deg: [0.0, 0.0, -3.2]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3548, 0.3483, 0.0]
  rpy_deg: [0.0, 0.0, -179.92]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1581, 0.3412, 0.0]
  rpy_deg: [0.0, 0.0, 16.3]
  scale: 1.1
- class: chips_can
  xyz: [0.2249, 0.0504, 0.0]
  rpy_deg: [0.0, 0.0, 83.65]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2346, 0.0949, 0.0]
  rpy_deg: [0.0, 0.0, -71.29]
  scale: 1.1
- class: sugar_box
  xyz: [-0.067, 0.1947, 0.0]
  rpy_deg: [0.0, 0.01, 111.36]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2581, 0.334, 0.0]
  rpy_deg: [0.0, 0.0, 126.31]
  scale: 1.0
- class: chips_can
  xyz: [-0.3525, 0.0549, 0.0]
  rpy_deg: [0.0, 0.0, -130.19]
  scale: 0.9
