format: msdm-scene/1
name: random_1000005
objects:
- class: tuna_fish_can
  xyz: [-0.2806, 0.3308, 0.0]
  rpy_deg: [0.0, 0.0, -167.34]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.0344, 0.0529, 0.0]
  rpy_deg: [0.0, 0.0, 69.22]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.1785, 0.2234, 0.0]
  rpy_deg: [0.0, 0.0, -115.66]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.2024, 0.2225, 0.0]
  rpy_deg: [0.0, 0.0, 10.61]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0644, 0.2527, 0.0]
  rpy_deg: [0.0, 0.0, -60.34]
  scale: 1.1
- class: cracker_box
  xyz: [0.1927, 0.1386, 0.0]
  rpy_deg: [0.0, 0.01, 61.09]
  scale: 1.0
- class: cracker_box
  xyz: [-0.2711, 0.138, 0.0]
  rpy_deg: [0.0, 0.0, -138.11]
  scale: 1.1
- class: mustard_bottle
  xyz: [0.2774, 0.2932, 0.0]
  rpy_deg: [0.0, 0.0, -129.84]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1077, 0.3377, 0.0]
  rpy_deg: [0.0, 0.0, 165.5]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.3363, 0.1154, 0.0]
  rpy_deg: [0.0, 0.0, -172.75]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.0487, 0.2072, 0.0]
  rpy_deg: [0.0, 0.0, 174.91]
  scale: 0.9
