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
      - 154
      - 203
      - 143
      accent:
      - 242
      - 34
      - 224
      text: null
      seed: 4970401207922914432
  repeat:
  - 2.9065515129237145
  - 4.1983521853342545
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 129
      - 172
      - 225
      accent:
      - 155
      - 167
      - 147
      text: null
      seed: 8499926646320478639
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 249
      - 71
      - 132
      accent:
      - 39
      - 69
      - 136
      text: null
      seed: 9575545002971645872
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.34230589377782367
  diffuse: 0.3694534055511771
  direction:
  - 0.12949378580723736
  - 0.46683610367626227
  - -1.0
  gain: 0.9615249765145033
objects:
- id: o0
  type: mug-blue
  at:
  - 0.5730096645954773
  - -0.22107454796114837
  yaw_deg: -7.370427551686284
  pictogram:
    task: hand-over
    size: 0.059108507203099514
    facing_deg: 193.15831159341596
    height: null
    tilt_deg: 6.53903315765846
- id: o1
  type: book
  at:
  - 0.6965895853686187
  - 0.14824187229511862
  yaw_deg: 16.524254300821873
  pictogram:
    task: hand-over
    size: 0.05933077948880134
    facing_deg: 196.49789205197817
    height: null
    tilt_deg: 7.173171672289569
- id: o2
  type: mug-white
  at:
  - 0.8213980867712738
  - -0.33253564950293235
  yaw_deg: -7.256023373192274
  pictogram:
    task: scratch
    size: 0.06150377980288503
    facing_deg: 145.16084425065532
    height: null
    tilt_deg: 12.783943520332333
- id: o3
  type: mug-blue
  at:
  - 0.6452576868470091
  - 0.3698394800315047
  yaw_deg: 18.054222821147007
  pictogram:
    task: scratch
    size: 0.04266915577817139
    facing_deg: 204.08049624651653
    height: null
    tilt_deg: 18.340750595624943
