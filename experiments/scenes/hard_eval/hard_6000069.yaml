format: msdm-scene/1
name: hard_6000069
objects:
- class: tuna_fish_can
  xyz: [0.1112, 0.2915, 0.0]
  rpy_deg: [0.0, 0.0, 62.16]
  scale: 1.0
- class: sugar_box
  xyz: [0.1215, 0.0938, 0.0]
  rpy_deg: [0.0, 0.0, 43.59]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.3044, 0.3459, 0.0]
  rpy_deg: [0.0, 0.0, 61.78]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2649, 0.1408, 0.0]
  rpy_deg: [0.0, 0.0, -63.4]
  scale: 1.0
- class: sugar_box
  xyz: [0.3306, 0.0488, 0.0]
  rpy_deg: [0.0, 0.0, 55.93]
  scale: 1.0
- class: cracker_box
  xyz: [-0.1653, 0.0516, 0.0]
  rpy_deg: [0.0, 0.0, 102.62]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.2802, 0.138, 0.0]
  rpy_deg: [0.0, 0.0, -35.11]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0515, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, 110.01]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0379, 0.1287, 0.0]
  rpy_deg: [0.0, 0.0, -72.33]
  scale: 1.1
- class: chips_can
  xyz: [-0.1725, 0.1527, 0.0]
  rpy_deg: [0.0, 0.0, -34.46]
  scale: 1.0
- class: pudding_box
  xyz: [0.3428, 0.2813, 0.0]
  rpy_deg: [0.0, 0.0, -132.78]
  scale: 0.9
- class: chips_can
  xyz: [0.0284, 0.057, 0.0]
  rpy_deg: [0.0, 0.0, 56.05]
  scale: 0.9
- class: mug
  xyz: [0.2245, 0.2783, 0.0]
  rpy_deg: [0.0, 0.0, -20.53]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1936, 0.2554, 0.0]
  rpy_deg: [0.0, 0.0, -129.99]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0955, 0.266, 0.0]
  rpy_deg: [0.0, 0.0, 30.76]
  scale: 1.0
- class: gelatin_box
  xyz: [0.0185, 0.269, 0.0]
  rpy_deg: [0.0, 0.0, 101.33]
  scale: 1.1
- class: mug
  xyz: [-0.2968, 0.2535, 0.0]
  rpy_deg: [0.0, 0.0, 152.46]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1762, 0.3504, 0.0]
  rpy_deg: [0.0, 0.0, -67.21]
  scale: 1.0
- class: chips_can
  xyz: [-0.353, 0.0747, 0.0]
  rpy_deg: [0.0, 0.0, 44.07]
  scale: 1.0
- class: chips_can
  xyz: [0.1503, 0.1565, 0.0]
  rpy_deg: [0.0, 0.0, 0.44]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2752, 0.3548, 0.0]
  rpy_deg: [0.0, 0.0, 118.85]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.069, 0.3365, 0.0]
  rpy_deg: [0.0, 0.0, 73.73]
  scale: 1.1
- class: gelatin_box
  xyz: [0.3549, 0.3306, 0.0]
  rpy_deg: [0.0, 0.0, 28.27]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.2125, 0.0588, 0.0]
  rpy_deg: [0.0, 0.0, 78.06]
  scale: 0.9
- class: chips_can
  xyz: [0.0616, 0.1634, 0.0]
  rpy_deg: [0.0, 0.0, -63.07]
  scale: 0.9
