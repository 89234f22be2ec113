table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 235
      - 216
      - 178
      accent:
      - 38
      - 35
      - 173
      text: null
      seed: 7213229713481294405
  repeat:
  - 2.742812286350487
  - 3.961839969172926
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 161
      - 75
      - 207
      accent:
      - 231
      - 203
      - 82
      text: null
      seed: 6686467175865282147
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.539253243286215
  diffuse: 0.3026822192337477
  direction:
  - 0.518076802633276
  - 0.30283454238753404
  - -1.0
  gain: 0.9665591441373109
objects:
- id: o0
  type: mug-white
  at:
  - 0.911133244019019
  - 0.03240260669713626
  yaw_deg: 19.18361633134223
  pictogram:
    task: place
    size: 0.05669304355049765
    facing_deg: 174.061188138684
    height: null
    tilt_deg: 10.835641213334428
- id: o1
  type: cup-red
  at:
  - 0.41420093700410693
  - 0.15956367973369145
  yaw_deg: -3.2833340214869935
  pictogram:
    task: place
    size: 0.040044666694752776
    facing_deg: 163.58398402152378
    height: null
    tilt_deg: 7.478474886530488
- id: o2
  type: tea-box
  at:
  - 0.737722992535092
  - 0.3190308009806393
  yaw_deg: -1.4519483995449178
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.6585677811322249
  - -0.11635076025721736
  yaw_deg: -11.799940501807818
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.45944688049080096
  - 0.3139449537206539
  yaw_deg: 21.771894978498317
  pictogram: null
- id: o5
  type: book
  at:
  - 0.39360784210107785
  - -0.1236999303280272
  yaw_deg: 17.51244935147517
  pictogram:
    task: switch-light
    size: 0.0424289240977742
    facing_deg: 196.0841201296283
    height: null
    tilt_deg: 17.299686600210748
