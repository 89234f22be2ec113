table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 7.488325582297577
  - 10.816470285540944
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 149
      - 137
      - 89
      accent:
      - 176
      - 129
      - 109
      text: null
      seed: 4695585620755854670
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6157188059382579
  diffuse: 0.6861234081853875
  direction:
  - -0.40103506062642613
  - -0.7352760252748202
  - -1.0
  gain: 1.1123631028483898
objects:
- id: o0
  type: book
  at:
  - 0.5365849933663396
  - 0.3677170694193356
  yaw_deg: 22.500876799413035
  pictogram:
    task: switch-light
    size: 0.05752969198545321
    facing_deg: 207.13315992691167
    height: null
    tilt_deg: 1.200936372750494
- id: o1
  type: mug-white
  at:
  - 0.7354586038955515
  - -0.03535121568322932
  yaw_deg: -28.404934875956236
  pictogram:
    task: switch-light
    size: 0.06880469898664623
    facing_deg: 148.6956266947975
    height: null
    tilt_deg: 13.502271674285513
- id: o2
  type: bottle-juice
  at:
  - 0.36092325457042035
  - -0.3217641495952244
  yaw_deg: -13.592812479665703
  pictogram:
    task: switch-light
    size: 0.05788850188769403
    facing_deg: 168.27183454322653
    height: null
    tilt_deg: 1.3713889970235238
- id: o3
  type: apple
  at:
  - 0.550358493062319
  - -0.39367036071573613
  yaw_deg: 25.767344491263522
  pictogram:
    task: switch-light
    size: 0.06880761672277
    facing_deg: 210.23910715343666
    height: null
    tilt_deg: 9.66218722293024
- id: o4
  type: tea-box
  at:
  - 0.6410949428232872
  - 0.21774658315474982
  yaw_deg: -28.724238318736074
  pictogram:
    task: fill-cup
    size: 0.04175114696831702
    facing_deg: 189.32724615891829
    height: null
    tilt_deg: 5.121084676139662
- id: o5
  type: bottle-juice
  at:
  - 0.9033222105301018
  - 0.14989984156841904
  yaw_deg: 23.380016408306986
  pictogram:
    task: switch-light
    size: 0.04107391050980848
    facing_deg: 202.50231023600173
    height: null
    tilt_deg: 15.424021395149392
