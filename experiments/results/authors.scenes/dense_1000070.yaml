format: msdm-scene/1
name: dense_1000070
objects:
- class: pudding_box
  xyz: [0.1976, 0.315, 0.0]
  rpy_deg: [0.0, 0.0, 153.03]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.2743, 0.1742, 0.0]
  rpy_deg: [0.0, 0.0, -104.34]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.0082, 0.0829, 0.0]
  rpy_deg: [0.0, 0.0, 53.4]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.0613, 0.3502, 0.0]
  rpy_deg: [0.0, 0.0, 24.99]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.174, 0.0656, 0.0]
  rpy_deg: [0.0, 0.0, -161.98]
  scale: 1.1
- class: pudding_box
  xyz: [0.2825, 0.1562, 0.0]
  rpy_deg: [0.0, 0.0, 68.37]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2995, 0.3242, 0.0]
  rpy_deg: [0.0, 0.0, -48.55]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.0441, 0.1805, 0.0]
  rpy_deg: [0.0, 0.0, 162.5]
  scale: 0.9
- class: master_chef_can
  xyz: [-0.0511, 0.1832, 0.0]
  rpy_deg: [0.0, 0.0, 93.79]
  scale: 1.0
- class: pudding_box
  xyz: [0.1426, 0.1453, 0.0]
  rpy_deg: [0.0, 0.0, 115.78]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0994, 0.2792, 0.0]
  rpy_deg: [0.0, 0.0, 78.61]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2123, 0.0533, 0.0]
  rpy_deg: [0.0, 0.0, -105.77]
  scale: 0.9
- class: mug
  xyz: [0.2909, 0.2706, 0.0]
  rpy_deg: [0.0, 0.0, 93.58]
  scale: 1.1
- class: tuna_fish_can
  xyz: [-0.2741, 0.0558, 0.0]
  rpy_deg: [0.0, 0.0, 3.19]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.2191, 0.2436, 0.0]
  rpy_deg: [0.0, 0.0, -135.21]
  scale: 1.1
- class: pudding_box
  xyz: [0.3429, 0.3233, 0.0]
  rpy_deg: [0.0, 0.0, 53.1]
  scale: 0.9
- class: mug
  xyz: [-0.0905, 0.0516, 0.0]
  rpy_deg: [0.0, 0.0, 15.81]
  scale: 1.1
- class: pudding_box
  xyz: [0.0571, 0.2808, 0.0]
  rpy_deg: [0.0, 0.0, 124.42]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.1316, 0.0624, 0.0]
  rpy_deg: [0.0, 0.0, -159.3]
  scale: 1.0
- class: chips_can
  xyz: [0.3438, 0.0513, 0.0]
  rpy_deg: [0.0, 0.0, -40.65]
  scale: 1.1
- class: mug
  xyz: [-0.1958, 0.343, 0.0]
  rpy_deg: [0.0, 0.0, 8.86]
  scale: 1.0
- class: chips_can
  xyz: [-0.3564, 0.2392, 0.0]
  rpy_deg: [0.0, 0.0, 6.36]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.1297, 0.2075, 0.0]
  rpy_deg: [0.0, 0.0, -142.68]
  scale: 1.0
- class: pudding_box
  xyz: [-0.3637, 0.3343, 0.0]
  rpy_deg: [0.0, 0.0, 162.62]
  scale: 0.9
- class: sugar_box
  xyz: [-0.3696, 0.0683, 0.0]
  rpy_deg: [0.0, 0.0, -178.79]
  scale: 1.1
