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
      - 141
      - 186
      - 191
      accent:
      - 157
      - 117
      - 177
      text: null
      seed: 12883085155409375229
  repeat:
  - 9.700160097006266
  - 14.011342362342385
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 164
      - 36
      - 222
      accent:
      - 183
      - 139
      - 246
      text: null
      seed: 2179968342806184837
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 29
      - 73
      - 104
      accent:
      - 241
      - 134
      - 95
      text: null
      seed: 8867579736241028283
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.41230140673349275
  diffuse: 0.8261502859424953
  direction:
  - 0.5886907632364466
  - 0.6402885541754697
  - -1.0
  gain: 1.1876058392701734
objects:
- id: o0
  type: plate
  at:
  - 0.4364430901526689
  - 0.35354927636375194
  yaw_deg: 25.736927623037843
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.9041395699112007
  - -0.40635851695759684
  yaw_deg: -28.36434987065865
  pictogram:
    task: hand-over
    size: 0.04365384467482866
    facing_deg: 206.0662678044156
    height: null
    tilt_deg: 12.046069198059207
- id: o2
  type: cup-red
  at:
  - 0.6297874092177829
  - 0.406450718488393
  yaw_deg: -19.145597592796065
  pictogram:
    task: pick
    size: 0.0434350798789342
    facing_deg: 203.36541289556322
    height: null
    tilt_deg: 14.383783092813044
- id: o3
  type: apple
  at:
  - 0.8624101814740517
  - -0.11318622176727469
  yaw_deg: 29.941042393056783
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.5757986629252217
  - -0.16726831384127083
  yaw_deg: -13.8817509658167
  pictogram:
    task: pick
    size: 0.061288577725602034
    facing_deg: 168.57369696784366
    height: null
    tilt_deg: 17.928107272780224
