format: msdm-scene/1
name: hard_6000132
objects:
- class: master_chef_can
  xyz: [-0.0496, 0.3436, 0.0]
  rpy_deg: [0.0, 0.0, -113.84]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2735, 0.1, 0.0]
  rpy_deg: [0.0, 0.0, -105.04]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2005, 0.2978, 0.0]
  rpy_deg: [0.0, 0.0, 152.08]
  scale: 1.0
- class: pudding_box
  xyz: [0.0866, 0.3114, 0.0]
  rpy_deg: [0.0, 0.0, -96.86]
  scale: 0.9
- class: mug
  xyz: [0.3235, 0.3222, 0.0]
  rpy_deg: [0.0, 0.0, 56.18]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.0427, 0.1013, 0.0]
  rpy_deg: [0.0, 0.0, 149.25]
  scale: 0.9
- class: master_chef_can
  xyz: [0.0944, 0.0786, 0.0]
  rpy_deg: [0.0, 0.0, -11.7]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1938, 0.3275, 0.0]
  rpy_deg: [-0.01, 0.0, 23.16]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.327, 0.2671, 0.0]
  rpy_deg: [0.0, 0.0, 84.81]
  scale: 1.0
- class: sugar_box
  xyz: [0.2379, 0.1702, 0.0]
  rpy_deg: [0.0, 0.0, 103.36]
  scale: 1.0
- class: pudding_box
  xyz: [-0.1198, 0.2702, 0.0]
  rpy_deg: [0.0, 0.0, -175.56]
  scale: 0.9
- class: pudding_box
  xyz: [0.0051, 0.2514, 0.0]
  rpy_deg: [-0.01, 0.0, -26.4]
  scale: 0.9
- class: wood_block
  xyz: [0.2693, 0.0658, 0.0]
  rpy_deg: [0.0, 0.0, 115.88]
  scale: 1.0
- class: pudding_box
  xyz: [0.1209, 0.2494, 0.0]
  rpy_deg: [0.0, 0.01, -46.1]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.2639, 0.2515, 0.0]
  rpy_deg: [0.0, 0.0, -130.63]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.3364, 0.1387, 0.0]
  rpy_deg: [0.0, 0.0, -162.14]
  scale: 0.9
- class: chips_can
  xyz: [-0.1324, 0.1367, 0.0]
  rpy_deg: [0.0, 0.0, 44.77]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2812, 0.3567, 0.0]
  rpy_deg: [0.0, 0.01, 59.53]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0698, 0.2486, 0.0]
  rpy_deg: [0.0, 0.0, -36.32]
  scale: 0.9
- class: sugar_box
  xyz: [0.1759, 0.1277, 0.0]
  rpy_deg: [0.0, -0.01, -148.25]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1561, 0.0532, 0.0]
  rpy_deg: [0.0, 0.0, -44.15]
  scale: 1.0
- class: sugar_box
  xyz: [0.0708, 0.1596, 0.0]
  rpy_deg: [0.0, 0.0, -65.0]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2371, 0.1656, 0.0]
  rpy_deg: [0.0, 0.0, 89.99]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2506, 0.3546, 0.0]
  rpy_deg: [-0.01, -0.01, -45.79]
  scale: 0.9
