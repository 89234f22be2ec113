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
      - 246
      - 97
      - 110
      accent:
      - 81
      - 236
      - 184
      text: null
      seed: 10472488908302509540
  repeat:
  - 4.579588501604054
  - 6.614961168983633
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 32
      - 155
      - 100
      accent:
      - 175
      - 77
      - 230
      text: null
      seed: 4978416074788939959
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.44940922332159533
  diffuse: 0.7993789919250448
  direction:
  - -0.2419648154094347
  - 0.7717754226699729
  - -1.0
  gain: 0.8825750350310434
objects:
- id: o0
  type: fork
  at:
  - 0.41431688682086965
  - -0.3785236303813614
  yaw_deg: 9.335683152536454
  pictogram:
    task: pick
    size: 0.043051260851718544
    facing_deg: 170.61038502549033
    height: null
    tilt_deg: 11.149915820031367
- id: o1
  type: hairbrush
  at:
  - 0.715593727281881
  - 0.41316571113395306
  yaw_deg: 4.340600477634354
  pictogram:
    task: place
    size: 0.05018520493598069
    facing_deg: 185.11266837728613
    height: null
    tilt_deg: 11.295150732771063
- id: o2
  type: plate
  at:
  - 0.5129240817947381
  - 0.0663256825777447
  yaw_deg: -4.5314104327124305
  pictogram:
    task: eat
    size: 0.05464089195784605
    facing_deg: 195.5947962642241
    height: null
    tilt_deg: 18.939136367601566
- id: o3
  type: mug-white
  at:
  - 0.7135421142275719
  - -0.4399316114788267
  yaw_deg: -2.5740790625517675
  pictogram:
    task: place
    size: 0.06801179463200194
    facing_deg: 182.18893530621528
    height: null
    tilt_deg: 1.8517941106051516
- id: o4
  type: fork
  at:
  - 0.6803807200004646
  - -0.0562417337511735
  yaw_deg: 18.202254006700826
  pictogram:
    task: place
    size: 0.04596896354160655
    facing_deg: 211.19818026467772
    height: null
    tilt_deg: 9.78999077932385
- id: o5
  type: mug-white
  at:
  - 0.9057787148858325
  - -0.4069606056321073
  yaw_deg: 24.037299345042378
  pictogram:
    task: hand-over
    size: 0.0646680414735566
    facing_deg: 160.09157460882415
    height: null
    tilt_deg: 16.819586484538696
- id: o6
  type: hairbrush
  at:
  - 0.5835300007366753
  - -0.3055985594186433
  yaw_deg: 0.6480736065181674
  pictogram:
    task: scratch
    size: 0.06966912526355554
    facing_deg: 185.3621251423024
    height: null
    tilt_deg: 17.431594136928517
- id: o7
  type: apple
  at:
  - 0.763134520751216
  - -0.2244192300285726
  yaw_deg: 20.30848824008033
  pictogram: null
