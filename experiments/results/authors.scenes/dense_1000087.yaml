format: msdm-scene/1
name: dense_1000087
objects:
- class: gelatin_box
  xyz: [-0.1679, 0.141, 0.0]
  rpy_deg: [0.0, 0.0, 160.26]
  scale: 1.1
- class: wood_block
  xyz: [-0.2925, 0.0846, 0.0]
  rpy_deg: [0.0, 0.0, 70.18]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2986, 0.2168, 0.0]
  rpy_deg: [0.0, 0.0, 24.72]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.0515, 0.3123, 0.0]
  rpy_deg: [0.0, 0.0, -2.44]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0649, 0.1252, 0.0]
  rpy_deg: [0.0, 0.0, 106.68]
  scale: 1.1
- class: chips_can
  xyz: [0.3154, 0.2935, 0.0]
  rpy_deg: [0.0, 0.0, -56.61]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1966, 0.3476, 0.0]
  rpy_deg: [0.0, 0.0, 71.98]
  scale: 1.1
- class: wood_block
  xyz: [0.2479, 0.1902, 0.0]
  rpy_deg: [0.0, 0.0, 13.17]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.1894, 0.278, 0.0]
  rpy_deg: [0.0, -0.01, 78.09]
  scale: 0.9
- class: cracker_box
  xyz: [0.2059, 0.3119, 0.0]
  rpy_deg: [0.0, 0.0, 130.8]
  scale: 0.9
- class: mug
  xyz: [0.3502, 0.0769, 0.0]
  rpy_deg: [0.0, 0.0, -73.49]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1762, 0.0503, 0.0]
  rpy_deg: [0.0, 0.0, -41.22]
  scale: 0.9
- class: chips_can
  xyz: [-0.0983, 0.107, 0.0]
  rpy_deg: [0.0, 0.0, -21.18]
  scale: 1.0
- class: sugar_box
  xyz: [0.3619, 0.2121, 0.0]
  rpy_deg: [0.0, 0.0, 1.45]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0264, 0.267, 0.0]
  rpy_deg: [0.0, 0.0, 151.97]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2628, 0.0638, 0.0]
  rpy_deg: [0.0, 0.0, -165.46]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1833, 0.0743, 0.0]
  rpy_deg: [0.0, 0.0, 0.78]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3298, 0.2905, 0.0]
  rpy_deg: [0.0, 0.0, 122.06]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1136, 0.3278, 0.0]
  rpy_deg: [0.0, 0.0, -22.84]
  scale: 1.1
- class: chips_can
  xyz: [-0.0657, 0.2177, 0.0]
  rpy_deg: [0.0, 0.0, 53.25]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0327, 0.0423, 0.0]
  rpy_deg: [0.0, 0.0, -104.33]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3545, 0.1256, 0.0]
  rpy_deg: [0.0, 0.0, 110.93]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1649, 0.1681, 0.0]
  rpy_deg: [0.0, 0.0, 175.63]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2364, 0.0664, 0.0]
  rpy_deg: [-0.01, -0.01, 165.15]
  scale: 0.9
