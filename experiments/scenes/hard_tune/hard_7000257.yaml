format: msdm-scene/1
name: hard_7000257
objects:
- class: cracker_box
  xyz: [0.1722, 0.1035, 0.0]
  rpy_deg: [0.0, 0.0, -70.35]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1543, 0.3485, 0.0]
  rpy_deg: [0.0, 0.0, -13.15]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0559, 0.3369, 0.0]
  rpy_deg: [0.0, 0.0, -55.3]
  scale: 1.0
- class: cracker_box
  xyz: [-0.3, 0.1024, 0.0]
  rpy_deg: [0.0, 0.0, -138.59]
  scale: 1.1
- class: cracker_box
  xyz: [0.0297, 0.1178, 0.0]
  rpy_deg: [0.0, 0.0, -65.79]
  scale: 1.1
- class: cracker_box
  xyz: [0.2509, 0.0476, 0.0]
  rpy_deg: [0.0, 0.0, 96.91]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2904, 0.3575, 0.0]
  rpy_deg: [0.0, 0.0, 84.85]
  scale: 1.0
- class: chips_can
  xyz: [-0.1711, 0.1019, 0.0]
  rpy_deg: [0.0, 0.0, 122.27]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0498, 0.3393, 0.0]
  rpy_deg: [0.0, 0.0, -133.51]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2711, 0.2838, 0.0]
  rpy_deg: [0.0, 0.0, 176.52]
  scale: 1.1
- class: wood_block
  xyz: [0.3245, 0.1445, 0.0]
  rpy_deg: [0.0, 0.0, 10.22]
  scale: 1.1
- class: sugar_box
  xyz: [-0.0938, 0.0626, 0.0]
  rpy_deg: [0.0, 0.0, -9.73]
  scale: 1.0
- class: sugar_box
  xyz: [0.0443, 0.0529, 0.0]
  rpy_deg: [0.0, 0.0, -65.5]
  scale: 1.0
- class: sugar_box
  xyz: [-0.2208, 0.1484, 0.0]
  rpy_deg: [0.0, 0.0, -59.05]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.3264, 0.2598, 0.0]
  rpy_deg: [0.0, 0.0, 149.0]
  scale: 1.1
- class: master_chef_can
  xyz: [0.1579, 0.2933, 0.0]
  rpy_deg: [0.0, 0.0, -139.66]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.144, 0.2514, 0.0]
  rpy_deg: [0.0, 0.0, 138.44]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2403, 0.2663, 0.0]
  rpy_deg: [0.0, 0.0, 73.44]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0188, 0.2602, 0.0]
  rpy_deg: [0.0, 0.0, 34.69]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3466, 0.2767, 0.0]
  rpy_deg: [0.0, 0.0, 19.66]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2454, 0.3512, 0.0]
  rpy_deg: [0.0, 0.0, -146.4]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3455, 0.3423, 0.0]
  rpy_deg: [0.0, 0.0, 37.96]
  scale: 0.9
