format: msdm-scene/1
name: random_1000085
objects:
- class: chips_can
  xyz: [-0.0913, 0.1666, 0.0]
  rpy_deg: [0.0, 0.0, 77.05]
  scale: 1.0
- class: pudding_box
  xyz: [0.2298, 0.2704, 0.0]
  rpy_deg: [-0.01, 0.0, -172.97]
  scale: 1.1
- class: mug
  xyz: [0.0922, 0.0829, 0.0]
  rpy_deg: [0.0, 0.0, -113.62]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.2401, 0.1706, 0.0]
  rpy_deg: [0.0, 0.0, 100.61]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.1887, 0.2465, 0.0]
  rpy_deg: [0.0, 0.0, -96.17]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.0379, 0.3794, 0.0293]
  rpy_deg: [90.07, 4.22, 23.24]
  scale: 0.9
- class: wood_block
  xyz: [-0.0576, 0.2807, 0.0]
  rpy_deg: [-0.01, -0.01, -59.65]
  scale: 1.0
- class: sugar_box
  xyz: [0.0991, 0.2291, 0.0]
  rpy_deg: [-0.01, -0.01, 166.53]
  scale: 0.9
- class: windex_bottle
  xyz: [0.248, 0.0903, 0.0]
  rpy_deg: [0.0, 0.0, 43.7]
  scale: 0.9
- class: mug
  xyz: [-0.3252, 0.341, 0.0]
  rpy_deg: [0.0, 0.0, -21.78]
  scale: 1.1
