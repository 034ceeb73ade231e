format: msdm-scene/1
name: hard_7000157
objects:
- class: sugar_box
  xyz: [-0.2515, 0.0694, 0.0]
  rpy_deg: [0.0, 0.01, -58.25]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1414, 0.2915, 0.0]
  rpy_deg: [0.0, 0.0, 112.69]
  scale: 0.9
- class: cracker_box
  xyz: [0.1859, 0.1222, 0.0]
  rpy_deg: [0.0, 0.0, 57.07]
  scale: 1.1
- class: chips_can
  xyz: [0.029, 0.0757, 0.0]
  rpy_deg: [0.0, 0.0, -146.49]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3257, 0.2518, 0.0]
  rpy_deg: [0.0, 0.0, -82.54]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0557, 0.319, 0.0]
  rpy_deg: [0.0, 0.0, -151.29]
  scale: 1.1
- class: mug
  xyz: [-0.2104, 0.2585, 0.0]
  rpy_deg: [0.0, 0.0, -136.64]
  scale: 1.0
- class: wood_block
  xyz: [0.3416, 0.0779, 0.0]
  rpy_deg: [0.0, 0.0, 164.52]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3278, 0.3088, 0.0]
  rpy_deg: [0.0, 0.0, -104.03]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0876, 0.0788, 0.0]
  rpy_deg: [0.0, 0.0, 157.65]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2128, 0.3425, 0.0]
  rpy_deg: [0.0, 0.0, -88.95]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.3047, 0.1308, 0.0]
  rpy_deg: [0.0, 0.0, 31.47]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0185, 0.1567, 0.0]
  rpy_deg: [0.0, 0.0, 81.7]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1133, 0.2979, 0.0]
  rpy_deg: [0.0, 0.01, 18.59]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2761, 0.1619, 0.0]
  rpy_deg: [0.0, 0.0, -105.12]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1655, 0.1492, 0.0]
  rpy_deg: [0.0, 0.0, 1.05]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2366, 0.3461, 0.0]
  rpy_deg: [0.0, 0.0, 131.04]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3329, 0.2412, 0.0]
  rpy_deg: [0.0, 0.0, -78.59]
  scale: 1.0
- class: gelatin_box
  xyz: [0.002, 0.2763, 0.0]
  rpy_deg: [0.0, 0.0, -136.22]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0915, 0.166, 0.0]
  rpy_deg: [0.0, 0.0, -92.65]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0552, 0.2696, 0.0]
  rpy_deg: [0.0, -0.01, -149.42]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.1354, 0.0615, 0.0]
  rpy_deg: [0.0, 0.0, 53.06]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3192, 0.3272, 0.0]
  rpy_deg: [0.0, 0.0, 144.02]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2033, 0.2479, 0.0]
  rpy_deg: [0.0, 0.0, -118.2]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.055, 0.3576, 0.0]
  rpy_deg: [0.0, 0.0, 96.88]
  scale: 0.9
