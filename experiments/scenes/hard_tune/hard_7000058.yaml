format: msdm-scene/1
name: hard_7000058
objects:
- class: chips_can
  xyz: [0.1521, 0.1084, 0.0]
  rpy_deg: [0.0, 0.0, 172.32]
  scale: 1.1
- class: mug
  xyz: [0.2781, 0.304, 0.0]
  rpy_deg: [0.0, 0.0, 78.27]
  scale: 0.9
- class: cracker_box
  xyz: [0.3134, 0.1001, 0.0]
  rpy_deg: [0.0, 0.0, -79.75]
  scale: 0.9
- class: wood_block
  xyz: [-0.3223, 0.1058, 0.0]
  rpy_deg: [0.0, 0.0, -166.72]
  scale: 0.9
- class: pudding_box
  xyz: [-0.1191, 0.2517, 0.0]
  rpy_deg: [0.0, 0.0, -77.63]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3137, 0.3351, 0.0]
  rpy_deg: [0.0, 0.0, 36.73]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0484, 0.1133, 0.0]
  rpy_deg: [0.0, 0.0, -55.49]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0893, 0.3165, 0.0]
  rpy_deg: [0.0, 0.0, 121.92]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2911, 0.2776, 0.0]
  rpy_deg: [0.0, 0.0, 129.51]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1574, 0.2827, 0.0]
  rpy_deg: [0.0, 0.0, -137.88]
  scale: 1.0
- class: mug
  xyz: [0.059, 0.327, 0.0]
  rpy_deg: [0.0, 0.0, -51.28]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1962, 0.0725, 0.0]
  rpy_deg: [0.0, 0.0, -61.71]
  scale: 1.0
- class: chips_can
  xyz: [0.05, 0.0649, 0.0]
  rpy_deg: [0.0, 0.0, 143.23]
  scale: 1.0
- class: mug
  xyz: [-0.2184, 0.3507, 0.0]
  rpy_deg: [0.0, 0.0, -97.77]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.2269, 0.168, 0.0]
  rpy_deg: [0.0, 0.0, 85.28]
  scale: 0.9
- class: pudding_box
  xyz: [0.001, 0.2598, 0.0]
  rpy_deg: [0.0, 0.0, -159.82]
  scale: 1.0
- class: pudding_box
  xyz: [0.2379, 0.2343, 0.0]
  rpy_deg: [0.0, 0.0, -76.03]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1999, 0.3568, 0.0]
  rpy_deg: [0.0, 0.0, -55.55]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3569, 0.2573, 0.0]
  rpy_deg: [0.0, 0.0, 13.55]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1783, 0.2734, 0.0]
  rpy_deg: [0.01, 0.0, -45.76]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3719, 0.257, 0.0]
  rpy_deg: [0.0, 0.0, -5.22]
  scale: 0.9
- class: wood_block
  xyz: [0.0669, 0.1579, 0.0]
  rpy_deg: [0.0, 0.0, -174.41]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2733, 0.218, 0.0]
  rpy_deg: [0.0, 0.0, 94.93]
  scale: 1.0
- class: sugar_box
  xyz: [0.2441, 0.152, 0.0]
  rpy_deg: [0.0, 0.0, -53.84]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0907, 0.2353, 0.0]
  rpy_deg: [-0.01, 0.01, -104.82]
  scale: 0.9
