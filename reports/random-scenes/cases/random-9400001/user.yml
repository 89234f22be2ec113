table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 9.222870677427201
  - 13.32192431183929
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 70
      - 135
      - 82
      accent:
      - 221
      - 21
      - 218
      text: null
      seed: 9772125273596929843
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 155
      - 154
      - 187
      accent:
      - 32
      - 58
      - 52
      text: null
      seed: 10227467621413118735
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5514220115707541
  diffuse: 0.3965023281808439
  direction:
  - -0.7261981765713398
  - -0.7544419651263674
  - -1.0
  gain: 0.7824674981257098
objects:
- id: o0
  type: mug-white
  at:
  - 0.6165799193343205
  - -0.00630780170652967
  yaw_deg: -21.363720650594466
  pictogram:
    task: drink
    size: 0.050221453259060286
    facing_deg: 153.94906659016326
    height: null
    tilt_deg: 1.8961065629159402
- id: o1
  type: spoon
  at:
  - 0.3381647613569045
  - 0.04009998555111363
  yaw_deg: -6.340531891295335
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.6955682648237824
  - 0.2049056866995465
  yaw_deg: -19.862624189532486
  pictogram:
    task: drink
    size: 0.06522656931375975
    facing_deg: 161.08106714756525
    height: null
    tilt_deg: 13.98515550797569
- id: o3
  type: lamp
  at:
  - 0.5588806037665583
  - -0.38803650713006
  yaw_deg: 14.856275958499054
  pictogram:
    task: switch-light
    size: 0.060796592062718494
    facing_deg: 214.4058954104667
    height: null
    tilt_deg: 17.68905592669883
- id: o4
  type: tea-box
  at:
  - 0.8597675389405757
  - 0.36639804249434554
  yaw_deg: -4.2013599786187115
  pictogram:
    task: place
    size: 0.06435352704571116
    facing_deg: 212.61494252483072
    height: null
    tilt_deg: 12.5960625286739
- id: o5
  type: mug-blue
  at:
  - 0.3288585514962368
  - -0.4258211395691234
  yaw_deg: -8.944571013807131
  pictogram:
    task: hand-over
    size: 0.05645083570591487
    facing_deg: 202.69164573089898
    height: null
    tilt_deg: 6.203224332071091
