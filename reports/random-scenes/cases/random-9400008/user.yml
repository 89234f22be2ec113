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
      - 112
      - 147
      - 48
      accent:
      - 37
      - 245
      - 226
      text: null
      seed: 13862748907725323797
  repeat:
  - 7.137803194977131
  - 10.310160170522524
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
      - 167
      - 51
      - 50
      accent:
      - 148
      - 25
      - 33
      text: null
      seed: 836675363800889799
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4664527391416738
  diffuse: 0.3234529389785973
  direction:
  - 0.3252308366334571
  - -0.6142163401064189
  - -1.0
  gain: 0.798474934574234
objects:
- id: o0
  type: spoon
  at:
  - 0.5962718524629754
  - 0.30286310381692083
  yaw_deg: -28.61232906318769
  pictogram:
    task: eat
    size: 0.06537904586200252
    facing_deg: 212.60960466883424
    height: null
    tilt_deg: 8.00489737951918
- id: o1
  type: spoon
  at:
  - 0.7963292271700602
  - 0.049290054465752145
  yaw_deg: -8.012799342990448
  pictogram:
    task: place
    size: 0.04927915941793796
    facing_deg: 210.84652776168042
    height: null
    tilt_deg: 14.804132489619985
- id: o2
  type: cup-red
  at:
  - 0.39542254058936643
  - -0.29056581782241886
  yaw_deg: -8.89615947287378
  pictogram:
    task: hand-over
    size: 0.05891194304528187
    facing_deg: 156.1459537458585
    height: null
    tilt_deg: 5.998728591182347
- id: o3
  type: bottle-juice
  at:
  - 0.5111292784971575
  - -0.07364129799662487
  yaw_deg: -0.13334599825935456
  pictogram:
    task: hand-over
    size: 0.04447361558335404
    facing_deg: 160.1904360829957
    height: null
    tilt_deg: 13.985533269448162
