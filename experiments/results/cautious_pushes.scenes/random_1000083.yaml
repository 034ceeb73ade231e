format: msdm-scene/1
name: random_1000083
objects:
- class: cracker_box
  xyz: [-0.0004, 0.0973, 0.0]
  rpy_deg: [0.0, 0.0, -32.99]
  scale: 1.0
- class: wood_block
  xyz: [0.3286, 0.1293, 0.0]
  rpy_deg: [0.0, 0.0, 53.94]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2671, 0.056, 0.0]
  rpy_deg: [0.0, 0.0, -19.74]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1507, 0.1793, 0.0]
  rpy_deg: [0.0, 0.0, 28.83]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2141, 0.291, 0.0]
  rpy_deg: [0.0, 0.0, 115.03]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2723, 0.3152, 0.0]
  rpy_deg: [0.0, 0.0, -148.61]
  scale: 0.9
- class: chips_can
  xyz: [0.1987, 0.1278, 0.0]
  rpy_deg: [0.0, 0.0, -112.76]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2849, 0.2272, 0.0]
  rpy_deg: [0.0, 0.0, -61.23]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.1764, 0.2114, 0.0]
  rpy_deg: [0.0, 0.0, -56.79]
  scale: 1.0
- class: cracker_box
  xyz: [-0.0447, 0.2613, 0.0]
  rpy_deg: [0.0, 0.0, 145.69]
  scale: 0.9
- class: mug
  xyz: [0.1411, 0.0486, 0.0]
  rpy_deg: [0.0, 0.0, -2.41]
  scale: 1.0
- class: mug
  xyz: [-0.3543, 0.1655, 0.0]
  rpy_deg: [0.0, 0.0, 91.65]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.0857, 0.3475, 0.0]
  rpy_deg: [0.0, 0.0, -66.04]
  scale: 1.0
- class: windex_bottle
  xyz: [0.1059, 0.3463, 0.0]
  rpy_deg: [0.0, 0.0, -105.78]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3035, 0.3183, 0.0]
  rpy_deg: [0.0, 0.0, -173.07]
  scale: 1.0
