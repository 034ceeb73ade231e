format: msdm-scene/1
name: dense_1000012
objects:
- class: windex_bottle
  xyz: [-0.0748, 0.242, 0.0]
  rpy_deg: [0.0, 0.0, -36.78]
  scale: 0.9
- class: cracker_box
  xyz: [0.2164, 0.3215, 0.0]
  rpy_deg: [0.0, 0.0, -89.14]
  scale: 0.9
- class: chips_can
  xyz: [0.1716, 0.1696, 0.0]
  rpy_deg: [0.0, 0.0, 123.34]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3312, 0.3458, 0.0]
  rpy_deg: [0.0, 0.0, -30.33]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1569, 0.0949, 0.0]
  rpy_deg: [0.0, 0.0, -106.22]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0334, 0.1766, 0.0]
  rpy_deg: [0.0, -0.01, 71.22]
  scale: 1.0
- class: pudding_box
  xyz: [0.1622, 0.0729, 0.0]
  rpy_deg: [0.0, 0.0, -73.97]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.3427, 0.1369, 0.0]
  rpy_deg: [0.0, 0.0, 13.45]
  scale: 1.0
- class: mug
  xyz: [-0.2942, 0.201, 0.0]
  rpy_deg: [0.0, 0.0, -130.19]
  scale: 1.1
- class: wood_block
  xyz: [-0.2049, 0.345, 0.0]
  rpy_deg: [0.0, 0.0, -104.89]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0498, 0.0879, 0.0]
  rpy_deg: [0.0, 0.0, -23.38]
  scale: 1.1
- class: chips_can
  xyz: [-0.3395, 0.057, 0.0]
  rpy_deg: [0.0, 0.0, -123.29]
  scale: 0.9
- class: sugar_box
  xyz: [0.3167, 0.0489, 0.0]
  rpy_deg: [0.0, 0.0, -120.95]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3141, 0.2163, 0.0]
  rpy_deg: [0.0, 0.0, -23.08]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2269, 0.258, 0.0]
  rpy_deg: [0.0, 0.0, 78.13]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.0437, 0.1246, 0.0]
  rpy_deg: [0.0, 0.0, -88.65]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.3546, 0.2748, 0.0]
  rpy_deg: [0.0, 0.0, 162.28]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0966, 0.2696, 0.0]
  rpy_deg: [0.0, 0.0, -21.42]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.007, 0.3416, 0.0]
  rpy_deg: [0.0, 0.0, -38.57]
  scale: 1.0
- class: sugar_box
  xyz: [0.1967, 0.2266, 0.0]
  rpy_deg: [0.0, 0.0, -114.25]
  scale: 1.1
- class: sugar_box
  xyz: [-0.1265, 0.1782, 0.0]
  rpy_deg: [0.0, 0.0, -129.69]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2354, 0.1388, 0.0]
  rpy_deg: [0.0, 0.0, -38.66]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0938, 0.3416, 0.0]
  rpy_deg: [0.0, 0.0, 55.61]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0232, 0.0423, 0.0]
  rpy_deg: [0.0, 0.0, -4.0]
  scale: 1.0
- class: mug
  xyz: [-0.1065, 0.3479, 0.0]
  rpy_deg: [0.0, 0.0, -97.59]
  scale: 1.0
