format: msdm-scene/1
name: random_1000092
objects:
- class: sugar_box
  xyz: [-0.0482, 0.3117, 0.0]
  rpy_deg: [0.0, 0.0, -109.98]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.2471, 0.2801, 0.0]
  rpy_deg: [0.0, 0.0, 15.28]
  scale: 1.0
- class: mustard_bottle
  xyz: [0.1726, 0.3576, 0.0]
  rpy_deg: [0.0, 0.0, -84.91]
  scale: 1.1
- class: pudding_box
  xyz: [0.0509, 0.1122, 0.0]
  rpy_deg: [0.0, 0.0, -111.13]
  scale: 1.0
- class: mug
  xyz: [0.261, 0.1019, 0.0]
  rpy_deg: [0.0, 0.0, -153.8]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1865, 0.177, 0.014]
  rpy_deg: [111.81, 90.0, -29.72]
  scale: 1.0
- class: mug
  xyz: [-0.2862, 0.224, 0.0]
  rpy_deg: [0.0, 0.0, 108.05]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.1562, 0.2357, 0.0]
  rpy_deg: [0.0, 0.0, 169.78]
  scale: 1.1
- class: cracker_box
  xyz: [0.0888, 0.2442, 0.0]
  rpy_deg: [0.0, 0.0, -168.85]
  scale: 0.9
- class: mug
  xyz: [-0.2644, 0.3462, 0.0]
  rpy_deg: [0.0, 0.0, -90.12]
  scale: 0.9
- class: chips_can
  xyz: [-0.0433, 0.2009, 0.0]
  rpy_deg: [0.0, 0.0, -158.71]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0965, 0.0627, 0.0]
  rpy_deg: [0.0, 0.0, -103.01]
  scale: 0.9
