format: msdm-scene/1
name: dense_1000066
objects:
- class: cracker_box
  xyz: [-0.1154, 0.2118, 0.0]
  rpy_deg: [0.0, 0.0, 41.47]
  scale: 0.9
- class: bleach_cleanser
  xyz: [-0.2401, 0.2751, 0.0]
  rpy_deg: [0.0, 0.0, -42.27]
  scale: 1.1
- class: pudding_box
  xyz: [0.3223, 0.2689, 0.0]
  rpy_deg: [0.0, 0.0, 123.62]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.1244, 0.2903, 0.0]
  rpy_deg: [0.0, 0.0, 19.55]
  scale: 1.1
- class: bleach_cleanser
  xyz: [0.2439, 0.1224, 0.0]
  rpy_deg: [0.0, 0.0, -162.75]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.3466, 0.3321, 0.0]
  rpy_deg: [0.0, 0.0, 138.53]
  scale: 1.1
- class: pudding_box
  xyz: [-0.215, 0.1328, 0.0]
  rpy_deg: [0.0, 0.01, 95.96]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.1802, 0.3732, 0.0]
  rpy_deg: [0.0, 0.0, -100.29]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.088, 0.1026, 0.0]
  rpy_deg: [0.0, 0.0, 134.7]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.0715, 0.2543, 0.0]
  rpy_deg: [0.0, -0.01, -124.94]
  scale: 1.1
- class: mustard_bottle
  xyz: [-0.0224, 0.1195, 0.0]
  rpy_deg: [0.0, 0.0, 167.86]
  scale: 1.1
- class: bleach_cleanser
  xyz: [-0.3216, 0.1781, 0.0]
  rpy_deg: [0.0, 0.0, 150.3]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0243, 0.3151, 0.0]
  rpy_deg: [0.0, 0.0, 170.04]
  scale: 1.0
- class: bleach_cleanser
  xyz: [-0.3015, 0.0571, 0.0]
  rpy_deg: [0.0, 0.0, -113.34]
  scale: 1.0
- class: tomato_soup_can
  xyz: [-0.0547, 0.3321, 0.0]
  rpy_deg: [0.0, 0.0, -173.87]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.2492, 0.3194, 0.0]
  rpy_deg: [0.0, 0.0, 81.55]
  scale: 1.1
- class: potted_meat_can
  xyz: [0.0439, 0.2202, 0.0]
  rpy_deg: [0.0, 0.0, -69.05]
  scale: 1.0
- class: mug
  xyz: [-0.159, 0.0581, 0.0]
  rpy_deg: [0.0, 0.0, -161.56]
  scale: 0.9
- class: potted_meat_can
  xyz: [0.3285, 0.1404, 0.0]
  rpy_deg: [0.0, 0.0, -130.95]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.1661, 0.1756, 0.0]
  rpy_deg: [0.0, 0.0, -40.41]
  scale: 1.1
- class: gelatin_box
  xyz: [0.174, 0.0602, 0.0]
  rpy_deg: [0.0, 0.0, -34.07]
  scale: 1.0
- class: gelatin_box
  xyz: [-0.0042, 0.0282, 0.0]
  rpy_deg: [0.0, 0.0, -95.93]
  scale: 1.1
- class: gelatin_box
  xyz: [-0.1935, 0.1907, 0.0]
  rpy_deg: [0.0, 0.0, 133.67]
  scale: 0.9
- class: gelatin_box
  xyz: [0.3253, 0.0482, 0.0]
  rpy_deg: [0.0, 0.0, 12.86]
  scale: 0.9
- class: gelatin_box
  xyz: [0.2365, 0.2403, 0.0]
  rpy_deg: [0.0, 0.0, -157.07]
  scale: 1.1
