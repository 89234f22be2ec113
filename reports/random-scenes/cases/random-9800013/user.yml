table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 100
      - 21
      - 74
      accent:
      - 155
      - 127
      - 121
      text: null
      seed: 17212090761126883261
  repeat:
  - 4.128020226661592
  - 5.962695882955632
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 58
      - 237
      - 95
      accent:
      - 132
      - 52
      - 124
      text: null
      seed: 8526053965570518587
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6277257602140552
  diffuse: 0.40482892569350765
  direction:
  - 0.16636502091512995
  - -0.664049000575584
  - -1.0
  gain: 0.876084432637577
objects:
- id: o0
  type: mug-blue
  at:
  - 0.8259029210931035
  - 0.2257940721625321
  yaw_deg: -4.729680169950406
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.3339998475595654
  - -0.15912408117981836
  yaw_deg: -16.602384919876798
  pictogram:
    task: hand-over
    size: 0.04250880810653267
    facing_deg: 156.68920634326875
    height: null
    tilt_deg: 18.056561144348088
- id: o2
  type: bottle-juice
  at:
  - 0.9075594730725751
  - -0.05936941091107078
  yaw_deg: 2.135590783122751
  pictogram:
    task: pick
    size: 0.06403758820544819
    facing_deg: 184.1050792124658
    height: null
    tilt_deg: 7.179602218010199
- id: o3
  type: mug-white
  at:
  - 0.7987272388650427
  - -0.35078726561750156
  yaw_deg: 28.07407661629219
  pictogram:
    task: pick
    size: 0.04576640028833645
    facing_deg: 171.35455684199115
    height: null
    tilt_deg: 5.809885125508649
