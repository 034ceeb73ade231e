format: msdm-scene/1
name: hard_6000080
objects:
- class: sugar_box
  xyz: [0.2494, 0.0834, 0.0]
  rpy_deg: [0.0, 0.0, 32.79]
  scale: 0.9
- class: wood_block
  xyz: [0.0391, 0.0536, 0.0]
  rpy_deg: [0.0, 0.0, 169.2]
  scale: 0.9
- class: pudding_box
  xyz: [0.2236, 0.3114, 0.0]
  rpy_deg: [0.0, 0.0, -139.45]
  scale: 0.9
- class: cracker_box
  xyz: [-0.2711, 0.1152, 0.0]
  rpy_deg: [0.0, 0.0, -79.27]
  scale: 1.0
- class: chips_can
  xyz: [-0.1441, 0.1248, 0.0]
  rpy_deg: [0.0, 0.0, -73.51]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1703, 0.0671, 0.0]
  rpy_deg: [0.0, 0.0, 120.64]
  scale: 1.0
- class: sugar_box
  xyz: [0.3354, 0.1062, 0.0]
  rpy_deg: [0.0, 0.0, 44.99]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1381, 0.2893, 0.0]
  rpy_deg: [0.0, 0.0, -162.11]
  scale: 0.9
- class: chips_can
  xyz: [0.015, 0.1536, 0.0]
  rpy_deg: [0.0, 0.0, -2.91]
  scale: 1.1
- class: pudding_box
  xyz: [0.0415, 0.3044, 0.0]
  rpy_deg: [0.0, 0.0, -75.65]
  scale: 0.9
- class: wood_block
  xyz: [-0.0647, 0.0798, 0.0]
  rpy_deg: [0.0, 0.0, 60.49]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.2749, 0.2516, 0.0]
  rpy_deg: [0.0, 0.0, 113.19]
  scale: 0.9
- class: chips_can
  xyz: [0.1439, 0.1567, 0.0]
  rpy_deg: [0.0, 0.0, 145.81]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3101, 0.3261, 0.0]
  rpy_deg: [0.0, 0.0, 179.52]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2456, 0.3398, 0.0]
  rpy_deg: [0.0, 0.0, -27.02]
  scale: 1.0
- class: mug
  xyz: [0.154, 0.2755, 0.0]
  rpy_deg: [0.0, 0.0, -135.33]
  scale: 1.1
- class: mug
  xyz: [-0.3432, 0.3428, 0.0]
  rpy_deg: [0.0, 0.0, 22.06]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.0434, 0.2692, 0.0]
  rpy_deg: [0.0, 0.0, -61.07]
  scale: 1.0
- class: pudding_box
  xyz: [0.258, 0.2371, 0.0]
  rpy_deg: [0.0, 0.0, 100.11]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1786, 0.0484, 0.0]
  rpy_deg: [0.0, 0.0, -92.25]
  scale: 1.1
- class: sugar_box
  xyz: [-0.3342, 0.0317, 0.0]
  rpy_deg: [0.0, 0.0, 82.98]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0203, 0.3518, 0.0]
  rpy_deg: [0.0, 0.0, 78.21]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0171, 0.2327, 0.0]
  rpy_deg: [0.0, 0.0, -17.37]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1005, 0.3587, 0.0]
  rpy_deg: [0.0, 0.0, -95.37]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3622, 0.2318, 0.0]
  rpy_deg: [0.0, 0.0, 44.13]
  scale: 0.9
