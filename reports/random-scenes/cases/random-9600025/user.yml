table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 3.340649239057548
  - 4.825382234194236
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 66
      - 224
      - 231
      accent:
      - 147
      - 74
      - 32
      text: null
      seed: 12774077557673847893
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 177
      - 187
      - 197
      accent:
      - 110
      - 154
      - 67
      text: null
      seed: 13884828245073328982
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.45602415568182625
  diffuse: 0.5509460034749306
  direction:
  - -0.35102301069587266
  - -0.6177896124914654
  - -1.0
  gain: 1.3886417479297353
objects:
- id: o0
  type: mug-blue
  at:
  - 0.48705812077683874
  - 0.4138719489751898
  yaw_deg: -19.05606682587432
  pictogram:
    task: place
    size: 0.04293112833191787
    facing_deg: 161.86529437849327
    height: null
    tilt_deg: 7.821040494370077
- id: o1
  type: cup-red
  at:
  - 0.8627703417820187
  - -0.0860766749042174
  yaw_deg: -21.36464703663385
  pictogram:
    task: pick
    size: 0.06047533066086134
    facing_deg: 176.4386059593232
    height: null
    tilt_deg: 3.6040332967284128
- id: o2
  type: mug-blue
  at:
  - 0.569577223128483
  - -0.31888819536012425
  yaw_deg: -18.02462573770481
  pictogram:
    task: pick
    size: 0.04718574412690711
    facing_deg: 158.40726707675515
    height: null
    tilt_deg: 4.5370840636145715
- id: o3
  type: hairbrush
  at:
  - 0.3965551145689426
  - -0.4018766812416609
  yaw_deg: -4.694866568375566
  pictogram: null
