format: msdm-scene/1
name: hard_7000037
objects:
- class: gelatin_box
  xyz: [0.1329, 0.326, 0.0]
  rpy_deg: [0.0, 0.0, -34.1]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1552, 0.2736, 0.0]
  rpy_deg: [0.0, 0.0, -41.88]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1235, 0.0901, 0.0]
  rpy_deg: [0.0, 0.0, -52.43]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.0123, 0.1181, 0.0]
  rpy_deg: [0.0, 0.0, 29.38]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3473, 0.3204, 0.0]
  rpy_deg: [0.0, 0.0, 32.23]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2135, 0.3135, 0.0]
  rpy_deg: [0.0, 0.0, 84.16]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3047, 0.2555, 0.0]
  rpy_deg: [0.0, 0.0, 145.99]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2667, 0.2742, 0.0]
  rpy_deg: [0.0, 0.0, 4.14]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.284, 0.0712, 0.0]
  rpy_deg: [0.0, 0.0, -84.56]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0649, 0.3234, 0.0]
  rpy_deg: [0.0, 0.0, 155.37]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.1919, 0.3408, 0.0]
  rpy_deg: [0.0, 0.0, -152.85]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3161, 0.0896, 0.0]
  rpy_deg: [0.0, 0.0, 68.39]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0884, 0.3365, 0.0]
  rpy_deg: [0.0, 0.0, -137.52]
  scale: 1.0
- class: wood_block
  xyz: [-0.1073, 0.0775, 0.0]
  rpy_deg: [0.0, 0.0, -64.06]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.212, 0.0569, 0.0]
  rpy_deg: [0.0, 0.0, 124.95]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3108, 0.1394, 0.0]
  rpy_deg: [0.0, 0.0, 97.58]
  scale: 1.1
- class: sugar_box
  xyz: [0.225, 0.158, 0.0]
  rpy_deg: [0.0, 0.0, 85.09]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1511, 0.1656, 0.0]
  rpy_deg: [0.0, 0.0, 93.38]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0338, 0.2618, 0.0]
  rpy_deg: [0.0, 0.0, -61.88]
  scale: 0.9
- class: pudding_box
  xyz: [0.0638, 0.2386, 0.0]
  rpy_deg: [0.0, 0.01, -70.68]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0119, 0.3407, 0.0]
  rpy_deg: [0.0, 0.0, -145.94]
  scale: 0.9
- class: chips_can
  xyz: [0.0709, 0.1489, 0.0]
  rpy_deg: [0.0, 0.0, -174.26]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.2998, 0.3554, 0.0]
  rpy_deg: [0.0, 0.0, -103.76]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1722, 0.2405, 0.0]
  rpy_deg: [0.0, 0.0, 50.8]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3285, 0.2347, 0.0]
  rpy_deg: [0.0, 0.0, -141.95]
  scale: 0.9
