format: msdm-scene/1
name: hard_7000027
objects:
- class: cracker_box
  xyz: [-0.3016, 0.0897, 0.0]
  rpy_deg: [0.0, 0.0, 139.13]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1314, 0.0944, 0.0]
  rpy_deg: [0.0, 0.0, -147.72]
  scale: 1.1
- class: cracker_box
  xyz: [0.2587, 0.1486, 0.0]
  rpy_deg: [0.0, 0.0, -81.56]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.2859, 0.3387, 0.0]
  rpy_deg: [0.0, 0.0, -68.04]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.059, 0.0894, 0.0]
  rpy_deg: [0.0, 0.0, -152.4]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1433, 0.0934, 0.0]
  rpy_deg: [0.0, 0.0, 167.11]
  scale: 1.1
- class: tomato_soup_can
  xyz: [-0.1063, 0.2866, 0.0]
  rpy_deg: [0.0, 0.0, -131.21]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0431, 0.119, 0.0]
  rpy_deg: [0.0, 0.0, -9.66]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1053, 0.2711, 0.0]
  rpy_deg: [0.0, 0.0, 27.35]
  scale: 1.1
- class: sugar_box
  xyz: [0.24, 0.0752, 0.0]
  rpy_deg: [0.0, 0.0, 105.5]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.338, 0.0682, 0.0]
  rpy_deg: [0.0, 0.0, 139.68]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2827, 0.3313, 0.0]
  rpy_deg: [0.0, 0.0, -74.62]
  scale: 0.9
- class: master_chef_can
  xyz: [0.2012, 0.2836, 0.0]
  rpy_deg: [0.0, 0.0, 114.93]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3493, 0.2529, 0.0]
  rpy_deg: [0.0, 0.0, -112.32]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0069, 0.3229, 0.0]
  rpy_deg: [0.0, 0.0, -81.66]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.2032, 0.2954, 0.0]
  rpy_deg: [0.0, 0.0, -47.98]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3276, 0.2667, 0.0]
  rpy_deg: [0.0, 0.0, 154.03]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1136, 0.3606, 0.0]
  rpy_deg: [0.0, 0.0, 83.48]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0784, 0.3626, 0.0]
  rpy_deg: [0.0, 0.0, -132.49]
  scale: 0.9
- class: gelatin_box
  xyz: [0.1897, 0.3613, 0.0]
  rpy_deg: [0.0, 0.0, -112.23]
  scale: 1.0
- class: mug
  xyz: [0.0479, 0.2538, 0.0]
  rpy_deg: [0.0, 0.0, -40.6]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.0363, 0.2465, 0.0]
  rpy_deg: [0.0, 0.0, -125.49]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2305, 0.0747, 0.0]
  rpy_deg: [0.0, -0.01, 133.68]
  scale: 0.9
- class: chips_can
  xyz: [-0.356, 0.1432, 0.0]
  rpy_deg: [0.0, 0.0, -42.6]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3585, 0.3236, 0.0]
  rpy_deg: [0.0, 0.0, 87.68]
  scale: 0.9
