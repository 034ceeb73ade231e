format: msdm-scene/1
name: hard_6000020
objects:
- class: bleach_cleanser
  xyz: [-0.0647, 0.0897, 0.0]
  rpy_deg: [0.0, 0.0, 142.5]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.044, 0.1391, 0.0]
  rpy_deg: [0.0, 0.0, 76.0]
  scale: 0.9
- class: tuna_fish_can
  xyz: [0.0035, 0.3563, 0.0]
  rpy_deg: [0.0, 0.0, 97.53]
  scale: 0.9
- class: master_chef_can
  xyz: [0.146, 0.2902, 0.0]
  rpy_deg: [0.0, 0.0, -13.51]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2613, 0.2637, 0.0]
  rpy_deg: [0.0, 0.0, -90.87]
  scale: 0.9
- class: windex_bottle
  xyz: [-0.2675, 0.0845, 0.0]
  rpy_deg: [0.0, 0.0, -15.68]
  scale: 0.9
- class: sugar_box
  xyz: [0.3716, 0.1468, 0.0]
  rpy_deg: [0.0, 0.0, -3.22]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2503, 0.1, 0.0]
  rpy_deg: [0.0, 0.0, -144.34]
  scale: 1.0
- class: wood_block
  xyz: [0.144, 0.0579, 0.0]
  rpy_deg: [0.0, 0.0, -75.65]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.1317, 0.2617, 0.0]
  rpy_deg: [0.0, 0.0, -1.41]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1469, 0.1445, 0.0]
  rpy_deg: [0.0, 0.0, -60.34]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3265, 0.3092, 0.0]
  rpy_deg: [0.0, 0.0, 93.69]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0254, 0.2787, 0.0]
  rpy_deg: [0.0, 0.0, 120.58]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.3608, 0.2342, 0.0]
  rpy_deg: [0.0, 0.0, -72.89]
  scale: 1.0
- class: potted_meat_can
  xyz: [-0.3206, 0.2938, 0.0]
  rpy_deg: [0.0, 0.0, 165.32]
  scale: 1.1
- class: chips_can
  xyz: [-0.1641, 0.0477, 0.0]
  rpy_deg: [0.0, 0.0, -10.16]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3392, 0.1388, 0.0]
  rpy_deg: [0.0, 0.0, -176.82]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2232, 0.3485, 0.0]
  rpy_deg: [0.0, 0.0, 64.21]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0917, 0.3515, 0.0]
  rpy_deg: [0.0, 0.0, -150.07]
  scale: 0.9
- class: mustard_bottle
  xyz: [0.3444, 0.0542, 0.0]
  rpy_deg: [0.0, -0.01, -117.48]
  scale: 0.9
- class: pudding_box
  xyz: [0.0803, 0.3351, 0.0]
  rpy_deg: [0.0, 0.0, 145.27]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0489, 0.2464, 0.0]
  rpy_deg: [0.0, 0.0, -110.22]
  scale: 1.0
- class: gelatin_box
  xyz: [0.247, 0.2772, 0.0]
  rpy_deg: [0.0, 0.0, 16.97]
  scale: 1.1
- class: sugar_box
  xyz: [0.0301, 0.0434, 0.0]
  rpy_deg: [0.0, 0.0, 70.93]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.2117, 0.2853, 0.0]
  rpy_deg: [0.0, 0.0, -140.68]
  scale: 1.0
