format: msdm-scene/1
name: hard_6000164
objects:
- class: tomato_soup_can
  xyz: [-0.2656, 0.3572, 0.0]
  rpy_deg: [0.0, 0.0, 15.84]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.2205, 0.069, 0.0]
  rpy_deg: [0.0, 0.0, -176.79]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.095, 0.337, 0.0]
  rpy_deg: [0.0, 0.0, -162.04]
  scale: 0.9
- class: gelatin_box
  xyz: [0.0647, 0.2654, 0.0]
  rpy_deg: [0.0, 0.0, -66.76]
  scale: 1.0
- class: windex_bottle
  xyz: [0.0484, 0.072, 0.0]
  rpy_deg: [0.0, 0.0, -18.32]
  scale: 0.9
- class: sugar_box
  xyz: [-0.1103, 0.0932, 0.0]
  rpy_deg: [0.0, 0.0, -97.7]
  scale: 1.1
- class: mug
  xyz: [0.1766, 0.2703, 0.0]
  rpy_deg: [0.0, 0.0, 140.34]
  scale: 1.1
- class: pudding_box
  xyz: [-0.2709, 0.261, 0.0]
  rpy_deg: [0.0, 0.0, -110.66]
  scale: 0.9
- class: wood_block
  xyz: [0.3265, 0.1083, 0.0]
  rpy_deg: [0.0, 0.0, -128.85]
  scale: 1.1
- class: cracker_box
  xyz: [0.2165, 0.081, 0.0]
  rpy_deg: [0.0, 0.0, 11.58]
  scale: 0.9
- class: wood_block
  xyz: [-0.2885, 0.1487, 0.0]
  rpy_deg: [0.0, 0.0, 100.12]
  scale: 0.9
- class: pudding_box
  xyz: [0.0414, 0.3378, 0.0]
  rpy_deg: [0.0, 0.0, -111.66]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1325, 0.0885, 0.0]
  rpy_deg: [0.0, 0.0, 173.58]
  scale: 1.0
- class: master_chef_can
  xyz: [0.2857, 0.2907, 0.0]
  rpy_deg: [0.0, 0.0, -104.22]
  scale: 0.9
- class: mug
  xyz: [-0.057, 0.2492, 0.0]
  rpy_deg: [0.0, 0.0, 172.2]
  scale: 1.1
- class: pudding_box
  xyz: [-0.1689, 0.3296, 0.0]
  rpy_deg: [0.0, 0.01, 16.72]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.3591, 0.3418, 0.0]
  rpy_deg: [0.0, 0.0, 132.09]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.3318, 0.0555, 0.0]
  rpy_deg: [0.0, 0.0, 68.71]
  scale: 1.1
- class: gelatin_box
  xyz: [0.0087, 0.3073, 0.0]
  rpy_deg: [0.0, 0.0, -117.12]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.0512, 0.1609, 0.0]
  rpy_deg: [0.0, 0.0, 79.0]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.2149, 0.343, 0.0]
  rpy_deg: [0.0, 0.0, -163.54]
  scale: 0.9
- class: mustard_bottle
  xyz: [-0.1892, 0.1578, 0.0]
  rpy_deg: [0.0, 0.0, -79.94]
  scale: 0.9
- class: pudding_box
  xyz: [0.3647, 0.3247, 0.0]
  rpy_deg: [0.0, 0.0, -174.69]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.3408, 0.2421, 0.0]
  rpy_deg: [0.0, 0.0, -117.3]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.192, 0.2764, 0.0]
  rpy_deg: [0.0, 0.01, -166.12]
  scale: 1.0
