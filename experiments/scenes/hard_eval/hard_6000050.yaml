format: msdm-scene/1
name: hard_6000050
objects:
- class: master_chef_can
  xyz: [-0.008, 0.3141, 0.0]
  rpy_deg: [0.0, 0.0, 67.66]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0959, 0.3221, 0.0]
  rpy_deg: [0.0, 0.0, -137.26]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.3261, 0.0672, 0.0]
  rpy_deg: [0.0, 0.0, 21.13]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0389, 0.1464, 0.0]
  rpy_deg: [0.0, 0.0, -90.64]
  scale: 1.0
- class: pudding_box
  xyz: [0.2587, 0.27, 0.0]
  rpy_deg: [0.0, 0.0, 77.17]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3478, 0.3145, 0.0]
  rpy_deg: [0.0, 0.0, -42.65]
  scale: 0.9
- class: chips_can
  xyz: [-0.2416, 0.1396, 0.0]
  rpy_deg: [0.0, 0.0, 64.74]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1722, 0.1024, 0.0]
  rpy_deg: [0.0, 0.0, -44.64]
  scale: 1.0
- class: cracker_box
  xyz: [0.3039, 0.1214, 0.0]
  rpy_deg: [0.0, 0.0, 47.72]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3061, 0.2519, 0.0]
  rpy_deg: [0.0, 0.0, 179.05]
  scale: 1.1
- class: mug
  xyz: [-0.2086, 0.262, 0.0]
  rpy_deg: [0.0, 0.0, 110.16]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.127, 0.3231, 0.0]
  rpy_deg: [0.0, 0.0, -82.77]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0732, 0.1133, 0.0]
  rpy_deg: [0.0, 0.0, -28.81]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3628, 0.3397, 0.0]
  rpy_deg: [0.0, 0.0, 164.02]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0601, 0.2454, 0.0]
  rpy_deg: [0.0, 0.0, 46.64]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.2354, 0.3367, 0.0]
  rpy_deg: [0.0, -0.01, -79.34]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0875, 0.2242, 0.0]
  rpy_deg: [0.0, 0.01, -80.57]
  scale: 1.1
- class: cracker_box
  xyz: [-0.1615, 0.0921, 0.0]
  rpy_deg: [0.0, 0.0, 160.22]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1628, 0.2329, 0.0]
  rpy_deg: [0.0, 0.0, 138.81]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2861, 0.3397, 0.0]
  rpy_deg: [0.0, 0.0, 173.92]
  scale: 0.9
- class: chips_can
  xyz: [-0.0798, 0.0551, 0.0]
  rpy_deg: [0.0, 0.0, -74.76]
  scale: 1.0
- class: sugar_box
  xyz: [0.2339, 0.0358, 0.0]
  rpy_deg: [0.0, 0.0, -92.22]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.331, 0.1554, 0.0]
  rpy_deg: [0.0, 0.0, -88.41]
  scale: 0.9
- class: chips_can
  xyz: [-0.2469, 0.0609, 0.0]
  rpy_deg: [0.0, 0.0, 97.83]
  scale: 0.9
