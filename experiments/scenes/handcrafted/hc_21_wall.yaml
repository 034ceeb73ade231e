format: msdm-scene/1
name: hc_21_wall
objects:
- class: mug
  xyz: [0.133, 0.356, 0.0]
  rpy_deg: [0.0, 0.0, 23.66]
  scale: 1.0
- class: cracker_box
  xyz: [0.0275, 0.262, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: windex_bottle
  xyz: [0.163, 0.272, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: bleach_cleanser
  xyz: [0.2685, 0.2645, 0.0]
  rpy_deg: [0.0, 0.0, 90.0]
  scale: 1.0
- class: master_chef_can
  xyz: [-0.3263, 0.1754, 0.0]
  rpy_deg: [0.0, 0.0, 200.02]
  scale: 1.0
- class: mug
  xyz: [-0.3169, 0.338, 0.0]
  rpy_deg: [0.0, 0.0, 201.23]
  scale: 1.0
- class: tomato_soup_can
  xyz: [0.2866, 0.0633, 0.0]
  rpy_deg: [0.0, 0.0, 204.99]
  scale: 1.0
- class: gelatin_box
  xyz: [0.2954, 0.1771, 0.0]
  rpy_deg: [0.0, 0.0, 80.31]
  scale: 1.0
