format: msdm-scene/1
name: hard_6000034
objects:
- class: windex_bottle
  xyz: [-0.3187, 0.0682, 0.0]
  rpy_deg: [0.0, 0.0, -83.79]
  scale: 1.0
- class: master_chef_can
  xyz: [0.3057, 0.313, 0.0]
  rpy_deg: [0.0, 0.0, -39.74]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0703, 0.292, 0.0]
  rpy_deg: [0.0, 0.0, 166.26]
  scale: 1.0
- class: windex_bottle
  xyz: [0.07, 0.1003, 0.0]
  rpy_deg: [0.0, 0.0, -130.71]
  scale: 1.0
- class: mug
  xyz: [-0.2078, 0.3006, 0.0]
  rpy_deg: [0.0, 0.0, -119.84]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.2987, 0.321, 0.0]
  rpy_deg: [0.0, 0.0, -120.84]
  scale: 1.1
- class: windex_bottle
  xyz: [-0.0471, 0.1439, 0.0]
  rpy_deg: [0.0, 0.0, 77.4]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0206, 0.2752, 0.0]
  rpy_deg: [0.0, 0.0, -59.19]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0925, 0.298, 0.0]
  rpy_deg: [0.0, 0.0, -146.17]
  scale: 1.0
- class: chips_can
  xyz: [0.2312, 0.1134, 0.0]
  rpy_deg: [0.0, 0.0, -42.06]
  scale: 1.0
- class: sugar_box
  xyz: [0.2994, 0.1378, 0.0]
  rpy_deg: [0.0, 0.0, 174.42]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1939, 0.2627, 0.0]
  rpy_deg: [0.0, 0.0, -162.03]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3505, 0.2442, 0.0]
  rpy_deg: [0.0, 0.0, -47.69]
  scale: 0.9
- class: potted_meat_can
  xyz: [-0.3412, 0.2786, 0.0]
  rpy_deg: [0.0, 0.0, -127.93]
  scale: 1.0
- class: windex_bottle
  xyz: [-0.1893, 0.093, 0.0]
  rpy_deg: [0.0, 0.0, 40.88]
  scale: 1.0
- class: chips_can
  xyz: [0.1607, 0.1529, 0.0]
  rpy_deg: [0.0, 0.0, 100.1]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.0024, 0.3282, 0.0]
  rpy_deg: [0.0, 0.0, -150.46]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.1338, 0.2508, 0.0]
  rpy_deg: [0.0, 0.0, -14.29]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1742, 0.3455, 0.0]
  rpy_deg: [0.0, 0.0, 15.49]
  scale: 0.9
- class: pudding_box
  xyz: [0.2451, 0.2719, 0.0]
  rpy_deg: [0.0, 0.0, -159.7]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2783, 0.3567, 0.0]
  rpy_deg: [0.0, -0.01, -114.22]
  scale: 1.0
- class: sugar_box
  xyz: [0.1714, 0.0474, 0.0]
  rpy_deg: [0.0, 0.0, 66.84]
  scale: 1.0
- class: chips_can
  xyz: [-0.2686, 0.1569, 0.0]
  rpy_deg: [0.0, 0.0, 128.78]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0421, 0.0578, 0.0]
  rpy_deg: [0.0, 0.0, -105.04]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1836, 0.3543, 0.0]
  rpy_deg: [0.0, 0.0, -106.25]
  scale: 1.0
