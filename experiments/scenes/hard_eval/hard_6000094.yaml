format: msdm-scene/1
name: hard_6000094
objects:
- class: cracker_box
  xyz: [0.0329, 0.0703, 0.0]
  rpy_deg: [0.0, 0.0, 75.41]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.2513, 0.1039, 0.0]
  rpy_deg: [0.0, 0.0, 65.98]
  scale: 0.9
- class: master_chef_can
  xyz: [0.1791, 0.2556, 0.0]
  rpy_deg: [0.0, 0.0, -170.45]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1443, 0.0772, 0.0]
  rpy_deg: [0.0, 0.0, 175.98]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1545, 0.3481, 0.0]
  rpy_deg: [0.0, 0.0, 34.85]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2853, 0.1286, 0.0]
  rpy_deg: [0.0, 0.0, -108.83]
  scale: 1.1
- class: wood_block
  xyz: [0.1716, 0.1056, 0.0]
  rpy_deg: [0.0, 0.0, -146.56]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.3654, 0.3432, 0.0]
  rpy_deg: [0.0, 0.0, -40.43]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0096, 0.3284, 0.0]
  rpy_deg: [0.0, 0.0, 54.89]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.1927, 0.2917, 0.0]
  rpy_deg: [0.0, 0.0, 107.69]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2524, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, 128.81]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.2974, 0.2722, 0.0]
  rpy_deg: [0.0, 0.0, 138.17]
  scale: 0.9
- class: wood_block
  xyz: [-0.3486, 0.1055, 0.0]
  rpy_deg: [0.0, 0.0, 176.45]
  scale: 0.9
- class: mug
  xyz: [-0.0503, 0.2571, 0.0]
  rpy_deg: [0.0, 0.0, 26.12]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.3349, 0.0502, 0.0]
  rpy_deg: [0.0, 0.0, -61.07]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0597, 0.3186, 0.0]
  rpy_deg: [0.0, 0.0, -42.91]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0939, 0.343, 0.0]
  rpy_deg: [0.0, 0.0, 127.17]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3135, 0.2721, 0.0]
  rpy_deg: [0.0, 0.0, -39.99]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.3523, 0.3321, 0.0]
  rpy_deg: [0.0, 0.0, 149.41]
  scale: 0.9
