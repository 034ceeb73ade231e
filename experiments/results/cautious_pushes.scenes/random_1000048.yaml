format: msdm-scene/1
name: random_1000048
objects:
- class: bleach_cleanser
  xyz: [-0.0014, 0.0523, 0.0]
  rpy_deg: [0.0, 0.0, 111.13]
  scale: 0.9
- class: sugar_box
  xyz: [-0.2128, 0.1273, 0.0]
  rpy_deg: [0.0, 0.0, 42.36]
  scale: 1.1
- class: sugar_box
  xyz: [0.0889, 0.2582, 0.0]
  rpy_deg: [0.0, 0.0, -45.76]
  scale: 0.9
- class: chips_can
  xyz: [0.0672, 0.1336, 0.0]
  rpy_deg: [0.0, 0.0, -88.5]
  scale: 1.0
- class: mug
  xyz: [-0.1611, 0.2412, 0.0]
  rpy_deg: [0.0, 0.0, 91.85]
  scale: 1.1
- class: mug
  xyz: [0.2472, 0.0873, 0.0]
  rpy_deg: [0.0, 0.0, -130.84]
  scale: 1.0
- class: mug
  xyz: [0.1555, 0.1161, 0.0]
  rpy_deg: [0.0, 0.0, -128.35]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.3301, 0.176, 0.0]
  rpy_deg: [0.0, 0.0, -155.49]
  scale: 1.1
- class: chips_can
  xyz: [0.3451, 0.1826, 0.0]
  rpy_deg: [0.0, 0.0, -23.46]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0275, 0.1603, 0.0]
  rpy_deg: [0.0, -0.01, 70.15]
  scale: 1.0
- class: wood_block
  xyz: [-0.0434, 0.3375, 0.0]
  rpy_deg: [0.0, 0.0, 35.11]
  scale: 0.9
