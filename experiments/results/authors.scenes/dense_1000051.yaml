format: msdm-scene/1
name: dense_1000051
objects:
- class: mustard_bottle
  xyz: [-0.1786, 0.2867, 0.0]
  rpy_deg: [0.0, 0.0, -124.28]
  scale: 1.0
- class: mug
  xyz: [-0.2783, 0.2617, 0.0]
  rpy_deg: [0.0, 0.0, 70.28]
  scale: 1.1
- class: tuna_fish_can
  xyz: [0.2525, 0.3292, 0.0]
  rpy_deg: [0.0, 0.0, -76.26]
  scale: 0.9
- class: tuna_fish_can
  xyz: [-0.0472, 0.1603, 0.0]
  rpy_deg: [0.0, 0.0, -72.72]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0829, 0.3285, 0.0]
  rpy_deg: [0.0, 0.0, -163.92]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1354, 0.0411, 0.0]
  rpy_deg: [0.0, 0.0, -118.86]
  scale: 1.0
- class: chips_can
  xyz: [0.0996, 0.146, 0.0]
  rpy_deg: [0.0, 0.0, 62.69]
  scale: 1.0
- class: sugar_box
  xyz: [-0.3583, 0.3263, 0.0]
  rpy_deg: [0.0, 0.0, -167.97]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0831, 0.2601, 0.0]
  rpy_deg: [0.0, 0.0, 78.95]
  scale: 1.1
- class: wood_block
  xyz: [-0.1393, 0.1371, 0.0]
  rpy_deg: [0.0, 0.0, -174.03]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.202, 0.2092, 0.0]
  rpy_deg: [0.0, 0.0, 93.23]
  scale: 1.1
- class: pudding_box
  xyz: [0.1894, 0.0698, 0.0]
  rpy_deg: [0.0, 0.0, 74.88]
  scale: 1.0
- class: wood_block
  xyz: [-0.2835, 0.1698, 0.0]
  rpy_deg: [0.0, 0.0, -102.99]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.2286, 0.0435, 0.0]
  rpy_deg: [0.0, 0.0, 139.11]
  scale: 0.9
- class: bleach_cleanser
  xyz: [0.0736, 0.0557, 0.0]
  rpy_deg: [0.0, 0.0, -62.32]
  scale: 0.9
- class: sugar_box
  xyz: [0.3268, 0.3245, 0.0]
  rpy_deg: [0.0, 0.0, 29.35]
  scale: 0.9
- class: sugar_box
  xyz: [0.3174, 0.1626, 0.0]
  rpy_deg: [0.0, 0.0, 32.2]
  scale: 1.1
- class: chips_can
  xyz: [-0.032, 0.3292, 0.0]
  rpy_deg: [0.0, 0.0, -82.36]
  scale: 1.1
- class: chips_can
  xyz: [-0.0676, 0.2377, 0.0]
  rpy_deg: [0.0, 0.0, -127.99]
  scale: 0.9
- class: mug
  xyz: [-0.319, 0.0631, 0.0]
  rpy_deg: [0.0, 0.0, 162.96]
  scale: 1.1
- class: tomato_soup_can
  xyz: [0.234, 0.1318, 0.0]
  rpy_deg: [0.0, 0.0, -96.75]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.0406, 0.0753, 0.0]
  rpy_deg: [0.0, 0.0, 85.31]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.2902, 0.3375, 0.0]
  rpy_deg: [0.0, -0.01, 104.46]
  scale: 0.9
- class: mug
  xyz: [0.3334, 0.0685, 0.0]
  rpy_deg: [0.0, 0.0, 137.14]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.1763, 0.3555, 0.0]
  rpy_deg: [0.0, 0.0, -34.0]
  scale: 1.1
