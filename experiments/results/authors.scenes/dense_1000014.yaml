format: msdm-scene/1
name: dense_1000014
objects:
- class: mug
  xyz: [0.3071, 0.0475, 0.0]
  rpy_deg: [0.0, 0.0, -1.23]
  scale: 0.9
- class: pudding_box
  xyz: [-0.3212, 0.3715, 0.0]
  rpy_deg: [0.0, 0.0, 93.74]
  scale: 1.0
- class: windex_bottle
  xyz: [0.3061, 0.3138, 0.0]
  rpy_deg: [0.0, 0.0, -54.91]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.1515, 0.1713, 0.0]
  rpy_deg: [0.0, 0.0, -23.65]
  scale: 1.0
- class: pudding_box
  xyz: [0.0105, 0.0789, 0.0]
  rpy_deg: [0.0, 0.0, 38.35]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3125, 0.2146, 0.0]
  rpy_deg: [0.0, 0.0, 11.07]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.0509, 0.2956, 0.0]
  rpy_deg: [0.0, 0.0, -120.38]
  scale: 1.0
- class: pudding_box
  xyz: [-0.2346, 0.074, 0.0]
  rpy_deg: [0.0, 0.0, 61.95]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1544, 0.061, 0.0]
  rpy_deg: [0.0, 0.0, 123.18]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.1346, 0.2433, 0.0]
  rpy_deg: [0.0, 0.0, 3.87]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0844, 0.0833, 0.0]
  rpy_deg: [0.0, 0.0, -100.16]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2195, 0.1454, 0.0]
  rpy_deg: [0.0, 0.0, -143.2]
  scale: 1.0
- class: wood_block
  xyz: [0.3288, 0.2044, 0.0]
  rpy_deg: [0.0, 0.0, -9.22]
  scale: 0.9
- class: cracker_box
  xyz: [-0.2102, 0.2988, 0.0]
  rpy_deg: [0.0, 0.0, -178.56]
  scale: 1.0
- class: cracker_box
  xyz: [0.0252, 0.1698, 0.0]
  rpy_deg: [0.0, 0.0, -147.22]
  scale: 1.1
- class: chips_can
  xyz: [0.2128, 0.3547, 0.0]
  rpy_deg: [0.0, 0.0, -153.81]
  scale: 1.0
- class: mug
  xyz: [-0.3333, 0.3026, 0.0]
  rpy_deg: [0.0, 0.0, 8.71]
  scale: 0.9
- class: wood_block
  xyz: [0.1226, 0.3362, 0.0]
  rpy_deg: [0.0, 0.0, -178.25]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3424, 0.0958, 0.0]
  rpy_deg: [0.0, 0.0, -166.07]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1255, 0.3337, 0.0]
  rpy_deg: [0.0, 0.0, 177.39]
  scale: 1.0
- class: pudding_box
  xyz: [0.11, 0.1774, 0.0]
  rpy_deg: [0.0, -0.01, -129.06]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.3377, 0.121, 0.0]
  rpy_deg: [0.0, 0.0, 96.12]
  scale: 0.9
