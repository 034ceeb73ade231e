format: msdm-scene/1
name: dense_1000065
objects:
- class: master_chef_can
  xyz: [0.3467, 0.3234, 0.0]
  rpy_deg: [0.0, 0.0, -48.87]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2423, 0.1451, 0.0]
  rpy_deg: [0.0, 0.0, 48.75]
  scale: 0.9
- class: chips_can
  xyz: [-0.3496, 0.3129, 0.0]
  rpy_deg: [0.0, 0.0, -95.53]
  scale: 0.9
- class: sugar_box
  xyz: [-0.29, 0.0773, 0.0]
  rpy_deg: [0.0, 0.0, -132.71]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0455, 0.2339, 0.0]
  rpy_deg: [0.0, 0.0, -1.11]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0437, 0.0678, 0.0]
  rpy_deg: [0.0, 0.0, -120.37]
  scale: 1.0
- class: tuna_fish_can
  xyz: [0.1269, 0.1255, 0.0]
  rpy_deg: [0.0, 0.0, -8.43]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2817, 0.2192, 0.0]
  rpy_deg: [0.0, 0.0, -130.72]
  scale: 1.0
- class: gelatin_box
  xyz: [0.198, 0.0579, 0.0]
  rpy_deg: [0.0, 0.0, -57.03]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1351, 0.3106, 0.0]
  rpy_deg: [0.0, 0.0, -60.08]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2983, 0.0693, 0.0]
  rpy_deg: [0.0, 0.0, -48.58]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0141, 0.1242, 0.0]
  rpy_deg: [0.0, 0.0, 42.31]
  scale: 0.9
- class: mug
  xyz: [-0.2817, 0.2155, 0.0]
  rpy_deg: [0.0, 0.0, -162.81]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.1991, 0.0664, 0.0]
  rpy_deg: [0.0, 0.0, -92.02]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0207, 0.3243, 0.0]
  rpy_deg: [0.0, 0.0, -97.63]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2515, 0.313, 0.0]
  rpy_deg: [0.0, 0.0, -50.68]
  scale: 0.9
- class: wood_block
  xyz: [-0.0511, 0.258, 0.0]
  rpy_deg: [0.0, 0.0, -10.26]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.1798, 0.2279, 0.0]
  rpy_deg: [0.0, 0.0, 165.11]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1012, 0.0379, 0.0]
  rpy_deg: [0.0, 0.0, -110.19]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2479, 0.3166, 0.0]
  rpy_deg: [0.0, 0.01, -43.26]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.118, 0.1339, 0.0]
  rpy_deg: [0.0, 0.0, -115.78]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1321, 0.3239, 0.0]
  rpy_deg: [0.0, 0.0, -165.47]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.22, 0.1419, 0.0]
  rpy_deg: [0.0, 0.0, -18.0]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.1205, 0.0418, 0.0]
  rpy_deg: [0.0, 0.0, 122.19]
  scale: 1.1
- class: chips_can
  xyz: [-0.3485, 0.1512, 0.0]
  rpy_deg: [0.0, 0.0, -35.14]
  scale: 1.1
