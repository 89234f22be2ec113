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
      - 146
      - 208
      - 187
      accent:
      - 187
      - 48
      - 73
      text: null
      seed: 10766575678770854534
  repeat:
  - 6.1448988808077
  - 8.875965050055568
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 206
      - 161
      - 85
      accent:
      - 90
      - 147
      - 121
      text: null
      seed: 16977388182622916070
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5595628092686593
  diffuse: 0.546397201781796
  direction:
  - 0.29719257053326165
  - 0.602424277721433
  - -1.0
  gain: 0.8930713923096133
objects:
- id: o0
  type: apple
  at:
  - 0.7473076363197442
  - -0.22554543759278356
  yaw_deg: 7.170257038811378
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.7525738065710453
  - 0.21854072665818755
  yaw_deg: 16.7552453072673
  pictogram:
    task: pick
    size: 0.05485807972283306
    facing_deg: 214.18348603300507
    height: null
    tilt_deg: 16.260881456053657
- id: o2
  type: apple
  at:
  - 0.7688073345078215
  - -0.4281012173422877
  yaw_deg: 28.662328159642314
  pictogram: null
- id: o3
  type: plate
  at:
  - 0.3279629329834477
  - -0.16557694666510334
  yaw_deg: -12.948947941833083
  pictogram: null
