format: msdm-scene/1
name: hard_6000153
objects:
- class: master_chef_can
  xyz: [-0.0204, 0.3014, 0.0]
  rpy_deg: [0.0, 0.0, 46.97]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1737, 0.0655, 0.0]
  rpy_deg: [0.0, 0.0, -46.06]
  scale: 0.9
- class: pudding_box
  xyz: [0.0541, 0.2885, 0.0]
  rpy_deg: [0.0, 0.0, 4.92]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1915, 0.3216, 0.0]
  rpy_deg: [0.0, 0.0, -69.15]
  scale: 1.1
- class: cracker_box
  xyz: [0.3301, 0.1095, 0.0]
  rpy_deg: [0.0, 0.0, -21.31]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0343, 0.1172, 0.0]
  rpy_deg: [0.0, 0.0, -103.9]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2682, 0.2413, 0.0]
  rpy_deg: [0.0, 0.0, -141.78]
  scale: 1.1
- class: cracker_box
  xyz: [-0.057, 0.1048, 0.0]
  rpy_deg: [0.0, 0.0, 18.23]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3235, 0.3302, 0.0]
  rpy_deg: [0.0, 0.0, -100.2]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2183, 0.3439, 0.0]
  rpy_deg: [0.0, 0.0, -30.56]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1958, 0.2418, 0.0]
  rpy_deg: [0.0, 0.0, -76.46]
  scale: 1.0
- class: mug
  xyz: [0.3044, 0.3127, 0.0]
  rpy_deg: [0.0, 0.0, -14.86]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.1168, 0.2842, 0.0]
  rpy_deg: [0.0, 0.0, 15.89]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3033, 0.1027, 0.0]
  rpy_deg: [0.0, 0.0, 130.86]
  scale: 1.0
- class: chips_can
  xyz: [0.0327, 0.0442, 0.0]
  rpy_deg: [0.0, 0.0, -97.77]
  scale: 0.9
- class: cracker_box
  xyz: [0.212, 0.1177, 0.0]
  rpy_deg: [0.0, 0.0, 123.92]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1029, 0.3314, 0.0]
  rpy_deg: [0.0, 0.0, 13.52]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1171, 0.2401, 0.0]
  rpy_deg: [0.0, 0.0, -133.64]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2549, 0.2719, 0.0]
  rpy_deg: [0.0, 0.0, 21.68]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0865, 0.3616, 0.0]
  rpy_deg: [0.0, 0.0, 96.33]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0421, 0.2345, 0.0]
  rpy_deg: [0.0, -0.01, -125.01]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2188, 0.1496, 0.0]
  rpy_deg: [0.0, 0.0, -2.44]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3252, 0.2402, 0.0]
  rpy_deg: [0.0, 0.0, -58.12]
  scale: 1.1
- class: sugar_box
  xyz: [0.1125, 0.1615, 0.0]
  rpy_deg: [0.0, -0.01, -117.07]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3519, 0.2319, 0.0]
  rpy_deg: [0.0, 0.0, -62.53]
  scale: 0.9
