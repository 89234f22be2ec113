table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 176
      - 40
      - 109
      accent:
      - 63
      - 116
      - 214
      text: null
      seed: 3404235297979831211
  repeat:
  - 4.455833439418562
  - 6.436203856937923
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
      - 246
      - 27
      - 186
      accent:
      - 141
      - 208
      - 116
      text: null
      seed: 2939791990675742393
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
  ambient: 0.6571655532180996
  diffuse: 0.41433245816980707
  direction:
  - 0.7731549803386597
  - -0.02179728264590719
  - -1.0
  gain: 0.9018915217963561
objects:
- id: o0
  type: mug-white
  at:
  - 0.8229372338707507
  - 0.39935277995462376
  yaw_deg: 28.49782131855651
  pictogram:
    task: pick
    size: 0.04629971536972423
    facing_deg: 187.29235477952193
    height: null
    tilt_deg: 4.630173825867163
- id: o1
  type: cup-red
  at:
  - 0.39310747543392466
  - -0.07194047961497195
  yaw_deg: 3.2844020621543564
  pictogram:
    task: pick
    size: 0.06598013301356209
    facing_deg: 165.57912170836897
    height: null
    tilt_deg: 16.554483368989985
- id: o2
  type: cup-red
  at:
  - 0.5514391683039283
  - -0.11352556512688002
  yaw_deg: 11.657019724249224
  pictogram:
    task: pick
    size: 0.04526784475604478
    facing_deg: 188.3730628610267
    height: null
    tilt_deg: 4.215964138224191
