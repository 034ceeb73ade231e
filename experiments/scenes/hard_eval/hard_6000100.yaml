format: msdm-scene/1
name: hard_6000100
objects:
- class: gelatin_box
  xyz: [0.0163, 0.2908, 0.0]
  rpy_deg: [0.0, 0.0, 150.63]
  scale: 0.9
- class: windex_bottle
  xyz: [0.1567, 0.0954, 0.0]
  rpy_deg: [0.0, 0.0, 150.29]
  scale: 0.9
- class: cracker_box
  xyz: [-0.0178, 0.1042, 0.0]
  rpy_deg: [0.0, 0.0, 10.32]
  scale: 0.9
- class: tomato_soup_can
  xyz: [-0.1869, 0.2427, 0.0]
  rpy_deg: [0.0, 0.0, -66.93]
  scale: 1.0
- class: mustard_bottle
  xyz: [-0.1659, 0.0725, 0.0]
  rpy_deg: [0.0, 0.0, -132.03]
  scale: 1.0
- class: tuna_fish_can
  xyz: [-0.122, 0.3375, 0.0]
  rpy_deg: [0.0, 0.0, -77.99]
  scale: 1.1
- class: cracker_box
  xyz: [0.2873, 0.1213, 0.0]
  rpy_deg: [0.0, 0.0, 56.59]
  scale: 1.1
- class: master_chef_can
  xyz: [-0.3157, 0.141, 0.0]
  rpy_deg: [0.0, 0.0, 131.58]
  scale: 1.1
- class: master_chef_can
  xyz: [0.3039, 0.2744, 0.0]
  rpy_deg: [0.0, 0.0, -162.1]
  scale: 0.9
- class: mug
  xyz: [0.1572, 0.3233, 0.0]
  rpy_deg: [0.0, 0.0, 144.72]
  scale: 1.1
- class: potted_meat_can
  xyz: [-0.3212, 0.2693, 0.0]
  rpy_deg: [0.0, 0.0, -5.32]
  scale: 0.9
- class: tomato_soup_can
  xyz: [0.3538, 0.3514, 0.0]
  rpy_deg: [0.0, 0.0, 97.64]
  scale: 1.1
- class: chips_can
  xyz: [-0.1516, 0.1612, 0.0]
  rpy_deg: [0.0, 0.0, -175.67]
  scale: 1.0
- class: potted_meat_can
  xyz: [0.0786, 0.2397, 0.0]
  rpy_deg: [0.0, 0.0, -78.12]
  scale: 1.1
- class: sugar_box
  xyz: [0.0873, 0.1437, 0.0]
  rpy_deg: [0.0, 0.01, -142.64]
  scale: 0.9
- class: pudding_box
  xyz: [-0.2644, 0.324, 0.0]
  rpy_deg: [0.0, 0.0, 27.96]
  scale: 0.9
- class: pudding_box
  xyz: [-0.0365, 0.2851, 0.0]
  rpy_deg: [0.0, 0.0, -30.95]
  scale: 1.1
- class: gelatin_box
  xyz: [0.2241, 0.3088, 0.0]
  rpy_deg: [0.0, 0.0, 153.13]
  scale: 1.1
- class: wood_block
  xyz: [0.2384, 0.0598, 0.0]
  rpy_deg: [0.0, 0.0, -31.82]
  scale: 0.9
- class: sugar_box
  xyz: [0.0571, 0.0891, 0.0]
  rpy_deg: [0.0, 0.0, -144.19]
  scale: 1.1
- class: chips_can
  xyz: [-0.2723, 0.0562, 0.0]
  rpy_deg: [0.0, 0.0, -49.96]
  scale: 0.9
- class: chips_can
  xyz: [-0.0904, 0.1037, 0.0]
  rpy_deg: [0.0, 0.0, 110.23]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.194, 0.3224, 0.0]
  rpy_deg: [0.0, -0.01, -156.16]
  scale: 0.9
- class: chips_can
  xyz: [-0.3597, 0.0548, 0.0]
  rpy_deg: [0.0, 0.0, 78.56]
  scale: 0.9
- class: gelatin_box
  xyz: [-0.3645, 0.3354, 0.0]
  rpy_deg: [0.0, 0.0, -179.4]
  scale: 1.1
