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
  - 2.9707347914919673
  - 4.291061365488397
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
      kind: speckle
      base:
      - 36
      - 63
      - 211
      accent:
      - 52
      - 197
      - 120
      text: null
      seed: 12020000111679580439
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
  ambient: 0.4982081008064295
  diffuse: 0.5591765518793999
  direction:
  - -0.6357450319131677
  - 0.6215937024332223
  - -1.0
  gain: 0.5923632474129732
objects:
- id: o0
  type: mug-white
  at:
  - 0.8299844219610066
  - 0.38640783857838773
  yaw_deg: -21.537615142208896
  pictogram:
    task: hand-over
    size: 0.05740542548381196
    facing_deg: 166.31652418410036
    height: null
    tilt_deg: 13.46963524579734
- id: o1
  type: mug-white
  at:
  - 0.6642079278902698
  - -0.35918001477380007
  yaw_deg: -24.08681579465444
  pictogram:
    task: drink
    size: 0.06207189543547291
    facing_deg: 155.19943548412323
    height: null
    tilt_deg: 0.4859438441131214
- id: o2
  type: cup-red
  at:
  - 0.8639286993399506
  - -0.16234199539640742
  yaw_deg: 28.345301327671258
  pictogram:
    task: place
    size: 0.06251352453131172
    facing_deg: 146.95324790826032
    height: null
    tilt_deg: 5.952744723210386
- id: o3
  type: fork
  at:
  - 0.5601737072999095
  - -0.041780969264665124
  yaw_deg: -23.380792417183628
  pictogram:
    task: pick
    size: 0.04350033435876028
    facing_deg: 212.9665906779258
    height: null
    tilt_deg: 12.462722647672235
- id: o4
  type: bottle-water
  at:
  - 0.769690842367077
  - 0.12080285860403173
  yaw_deg: 9.022066934770358
  pictogram: null
