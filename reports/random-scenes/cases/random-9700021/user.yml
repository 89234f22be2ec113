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
      - 207
      - 36
      - 43
      accent:
      - 28
      - 191
      - 101
      text: null
      seed: 4274811424402197236
  repeat:
  - 4.1589650355606285
  - 6.007393940254241
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 123
      - 63
      - 172
      accent:
      - 65
      - 44
      - 37
      text: null
      seed: 8899032669194930598
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 190
      - 53
      - 86
      accent:
      - 233
      - 185
      - 133
      text: null
      seed: 3117397942963132002
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.46354672715984535
  diffuse: 0.36670357684778215
  direction:
  - 0.024745828266787506
  - -0.6980134885782672
  - -1.0
  gain: 0.871272737433809
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.5342034656186089
  - -0.44463151754645613
  yaw_deg: -4.582947967537443
  pictogram:
    task: pick
    size: 0.06120145424825603
    facing_deg: 186.2402808674223
    height: null
    tilt_deg: 10.725843729779175
- id: o1
  type: bottle-water
  at:
  - 0.704190961672263
  - 0.017938104370659413
  yaw_deg: 2.3266619979701986
  pictogram:
    task: place
    size: 0.05413152522357127
    facing_deg: 179.3146786344989
    height: null
    tilt_deg: 7.351520545486743
- id: o2
  type: book
  at:
  - 0.8939030023188645
  - 0.24742118275153813
  yaw_deg: 2.8699598120536436
  pictogram:
    task: hand-over
    size: 0.06152645052445434
    facing_deg: 159.84429857337517
    height: null
    tilt_deg: 0.6955204110699809
- id: o3
  type: apple
  at:
  - 0.8978521773388866
  - -0.45426345882083696
  yaw_deg: -10.335534087567666
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.3293913353248145
  - -0.2208206862158123
  yaw_deg: 3.266712791375575
  pictogram:
    task: place
    size: 0.0587070058908112
    facing_deg: 161.37669278758403
    height: null
    tilt_deg: 18.222066598881295
- id: o5
  type: plate
  at:
  - 0.338909154980039
  - -0.4010587187800552
  yaw_deg: -4.425702285084313
  pictogram:
    task: eat
    size: 0.06105209337149098
    facing_deg: 205.9259328197044
    height: null
    tilt_deg: 9.37495612093159
- id: o6
  type: plate
  at:
  - 0.5123142128096594
  - 0.006783814092325535
  yaw_deg: -18.806965525365893
  pictogram:
    task: place
    size: 0.06320507650788319
    facing_deg: 197.74416813326127
    height: null
    tilt_deg: 19.75417337779648
- id: o7
  type: spoon
  at:
  - 0.6373885301811462
  - -0.2739143838899075
  yaw_deg: 23.020803177501463
  pictogram:
    task: eat
    size: 0.05194910860492123
    facing_deg: 197.50311443249404
    height: null
    tilt_deg: 10.014198091680257
