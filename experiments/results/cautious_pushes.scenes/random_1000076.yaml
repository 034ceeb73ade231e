format: msdm-scene/1
name: random_1000076
objects:
- class: tomato_soup_can
  xyz: [0.3098, 0.0725, 0.0]
  rpy_deg: [0.0, 0.0, -134.98]
  scale: 1.0
- class: gelatin_box
  xyz: [0.1822, 0.2973, 0.0]
  rpy_deg: [0.0, 0.0, -127.87]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2344, 0.19, 0.0175]
  rpy_deg: [99.69, 89.99, -14.24]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0885, 0.0626, 0.0]
  rpy_deg: [0.0, 0.0, -89.92]
  scale: 1.1
- class: gelatin_box
  xyz: [0.1137, 0.2565, 0.0]
  rpy_deg: [0.0, 0.01, -65.67]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.0798, 0.163, 0.0]
  rpy_deg: [0.0, 0.0, 148.29]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.117, 0.1707, 0.0]
  rpy_deg: [0.0, 0.0, 163.58]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.1106, 0.3438, 0.0]
  rpy_deg: [0.0, 0.0, -110.1]
  scale: 1.0
- class: mug
  xyz: [-0.1789, 0.2447, 0.0]
  rpy_deg: [0.0, 0.0, 164.53]
  scale: 1.1
- class: pudding_box
  xyz: [-0.0476, 0.2911, 0.0]
  rpy_deg: [0.0, 0.0, -30.24]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3145, 0.2709, 0.0]
  rpy_deg: [0.0, 0.0, -153.33]
  scale: 0.9
- class: gelatin_box
  xyz: [0.208, 0.0812, 0.0]
  rpy_deg: [0.01, 0.0, 6.13]
  scale: 1.1
- class: windex_bottle
  xyz: [0.1313, 0.0746, 0.0]
  rpy_deg: [0.0, 0.0, 115.15]
  scale: 0.9
- class: windex_bottle
  xyz: [0.0517, 0.3198, 0.0]
  rpy_deg: [0.0, 0.0, 170.83]
  scale: 0.9
