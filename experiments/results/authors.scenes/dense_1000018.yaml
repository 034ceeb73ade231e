format: msdm-scene/1
name: dense_1000018
objects:
- class: sugar_box
  xyz: [0.3647, 0.1422, 0.0]
  rpy_deg: [0.0, 0.0, 159.13]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1375, 0.1795, 0.0]
  rpy_deg: [0.0, 0.0, 10.14]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1285, 0.2961, 0.0]
  rpy_deg: [0.0, 0.0, -65.24]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2261, 0.0796, 0.0]
  rpy_deg: [0.0, 0.0, 90.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0668, 0.1462, 0.0]
  rpy_deg: [0.0, 0.0, 155.42]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1085, 0.0807, 0.0]
  rpy_deg: [0.0, 0.0, 179.79]
  scale: 0.9
- class: pudding_box
  xyz: [0.1956, 0.2015, 0.0]
  rpy_deg: [0.0, 0.0, -8.79]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0986, 0.0549, 0.0]
  rpy_deg: [0.0, 0.0, 94.35]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.0011, 0.32, 0.0]
  rpy_deg: [0.0, 0.0, 93.12]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.3232, 0.3116, 0.0]
  rpy_deg: [0.0, 0.0, -76.89]
  scale: 0.9
- class: sugar_box
  xyz: [0.3208, 0.3266, 0.0]
  rpy_deg: [0.0, 0.0, -53.17]
  scale: 1.1
- class: chips_can
  xyz: [-0.2687, 0.3555, 0.0]
  rpy_deg: [0.0, 0.0, 176.92]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3194, 0.2284, 0.0]
  rpy_deg: [0.0, 0.0, -176.33]
  scale: 1.1
- class: wood_block
  xyz: [-0.2309, 0.2516, 0.0]
  rpy_deg: [0.0, 0.0, 88.65]
  scale: 1.0
- class: mug
  xyz: [-0.1117, 0.2743, 0.0]
  rpy_deg: [0.0, 0.0, 2.3]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2727, 0.1247, 0.0]
  rpy_deg: [0.0, 0.0, 13.81]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1864, 0.327, 0.0]
  rpy_deg: [0.01, 0.0, 164.55]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.0238, 0.1146, 0.0]
  rpy_deg: [0.0, 0.0, -179.05]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2704, 0.1622, 0.0]
  rpy_deg: [0.0, 0.0, 41.71]
  scale: 0.9
- class: sugar_box
  xyz: [0.0806, 0.1853, 0.0]
  rpy_deg: [0.0, 0.0, 11.69]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.341, 0.0611, 0.0]
  rpy_deg: [0.0, 0.01, 84.02]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0345, 0.2222, 0.0]
  rpy_deg: [0.0, 0.0, 98.94]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1696, 0.3387, 0.0]
  rpy_deg: [0.0, 0.0, 109.07]
  scale: 1.0
- class: chips_can
  xyz: [-0.3477, 0.1606, 0.0]
  rpy_deg: [0.0, 0.0, 54.35]
  scale: 0.9
- class: sugar_box
  xyz: [0.3416, 0.0511, 0.0]
  rpy_deg: [0.0, 0.0, 105.71]
  scale: 0.9
