format: msdm-scene/1
name: hard_7000013
objects:
- class: gelatin_box
  xyz: [0.2446, 0.2658, 0.0]
  rpy_deg: [0.0, 0.0, 99.0]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3176, 0.0712, 0.0]
  rpy_deg: [0.0, -0.01, -37.03]
  scale: 0.9
- class: cracker_box
  xyz: [0.2479, 0.1501, 0.0]
  rpy_deg: [0.0, 0.0, 70.4]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.1927, 0.1244, 0.0]
  rpy_deg: [0.0, 0.0, 93.76]
  scale: 1.1
- class: wood_block
  xyz: [0.229, 0.0697, 0.0]
  rpy_deg: [0.0, 0.0, 62.84]
  scale: 1.0
- class: mug
  xyz: [0.2968, 0.3559, 0.0]
  rpy_deg: [0.0, 0.0, -11.3]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0515, 0.2792, 0.0]
  rpy_deg: [0.0, 0.0, 72.37]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.3107, 0.1553, 0.0]
  rpy_deg: [0.0, 0.0, -93.93]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.2174, 0.3219, 0.0]
  rpy_deg: [0.0, 0.0, 145.96]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.1115, 0.3315, 0.0]
  rpy_deg: [0.0, 0.0, -104.44]
  scale: 1.0
- class: wood_block
  xyz: [0.0022, 0.1154, 0.0]
  rpy_deg: [0.0, 0.0, 66.46]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2767, 0.2522, 0.0]
  rpy_deg: [0.0, 0.0, 71.38]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.1065, 0.0851, 0.0]
  rpy_deg: [0.0, 0.0, 5.78]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3152, 0.3158, 0.0]
  rpy_deg: [0.0, 0.0, 98.09]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.1543, 0.2595, 0.0]
  rpy_deg: [0.0, 0.0, 49.99]
  scale: 1.0
- class: mug
  xyz: [0.0265, 0.3446, 0.0]
  rpy_deg: [0.0, 0.0, 164.68]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3408, 0.2474, 0.0]
  rpy_deg: [0.0, 0.0, 126.94]
  scale: 0.9
- class: cracker_box
  xyz: [-0.11, 0.0393, 0.0]
  rpy_deg: [0.0, 0.0, -91.78]
  scale: 0.9
- class: sugar_box
  xyz: [-0.0907, 0.1407, 0.0]
  rpy_deg: [0.0, 0.0, 158.69]
  scale: 1.1
- class: sugar_box
  xyz: [0.3673, 0.0941, 0.0]
  rpy_deg: [0.0, 0.0, -172.21]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.046, 0.2407, 0.0]
  rpy_deg: [0.0, 0.0, 177.84]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2301, 0.3405, 0.0]
  rpy_deg: [0.0, 0.0, -5.19]
  scale: 1.1
- class: sugar_box
  xyz: [-0.2397, 0.0506, 0.0]
  rpy_deg: [0.0, 0.0, -92.66]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.1366, 0.256, 0.0]
  rpy_deg: [0.0, 0.0, 41.73]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.3099, 0.3536, 0.0]
  rpy_deg: [0.0, 0.01, -90.58]
  scale: 0.9
