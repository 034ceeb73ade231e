format: msdm-scene/1
name: hard_6000056
objects:
- class: cracker_box
  xyz: [-0.1139, 0.1068, 0.0]
  rpy_deg: [0.0, 0.0, -148.92]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1926, 0.2789, 0.0]
  rpy_deg: [0.0, 0.0, 160.18]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1173, 0.2796, 0.0]
  rpy_deg: [0.0, 0.0, -15.39]
  scale: 1.0
- class: windex_bottle
  xyz: [0.102, 0.0775, 0.0]
  rpy_deg: [0.0, 0.0, 110.07]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0728, 0.3402, 0.0]
  rpy_deg: [0.0, 0.0, 28.37]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2957, 0.3283, 0.0]
  rpy_deg: [0.0, 0.0, -35.43]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2109, 0.3424, 0.0]
  rpy_deg: [0.0, 0.0, 48.99]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2341, 0.2523, 0.0]
  rpy_deg: [0.0, 0.0, 38.68]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0337, 0.2423, 0.0]
  rpy_deg: [0.0, 0.0, -124.96]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2645, 0.2308, 0.0]
  rpy_deg: [0.0, 0.0, 100.4]
  scale: 0.9
- class: sugar_box
  xyz: [0.0078, 0.0999, 0.0]
  rpy_deg: [0.0, 0.0, 143.39]
  scale: 0.9
- class: chips_can
  xyz: [0.2494, 0.1118, 0.0]
  rpy_deg: [0.0, 0.0, 155.3]
  scale: 1.1
- class: wood_block
  xyz: [-0.2377, 0.0781, 0.0]
  rpy_deg: [0.0, 0.0, -85.46]
  scale: 1.0
- class: chips_can
  xyz: [-0.3295, 0.1199, 0.0]
  rpy_deg: [0.0, 0.0, -171.29]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0998, 0.2726, 0.0]
  rpy_deg: [0.0, 0.0, -99.68]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3395, 0.3385, 0.0]
  rpy_deg: [0.0, 0.0, -28.38]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3247, 0.1391, 0.0]
  rpy_deg: [0.0, 0.0, 8.77]
  scale: 1.0
- class: sugar_box
  xyz: [0.219, 0.0464, 0.0]
  rpy_deg: [0.0, 0.0, 61.16]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0443, 0.1472, 0.0]
  rpy_deg: [0.0, 0.0, 0.35]
  scale: 1.1
- class: pudding_box
  xyz: [0.0836, 0.3619, 0.0]
  rpy_deg: [0.0, 0.0, 104.82]
  scale: 1.0
- class: chips_can
  xyz: [0.0887, 0.1619, 0.0]
  rpy_deg: [0.0, 0.0, 86.13]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1796, 0.2703, 0.0]
  rpy_deg: [0.0, 0.0, -143.25]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3491, 0.2563, 0.0]
  rpy_deg: [0.0, 0.0, 64.25]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3448, 0.0543, 0.0]
  rpy_deg: [0.0, 0.0, -101.92]
  scale: 1.0
- class: sugar_box
  xyz: [0.1726, 0.1797, 0.0]
  rpy_deg: [0.0, 0.0, -85.67]
  scale: 0.9
