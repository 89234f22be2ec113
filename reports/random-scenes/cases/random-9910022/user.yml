table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 93
      - 201
      - 230
      accent:
      - 37
      - 136
      - 177
      text: null
      seed: 16733481524119104391
  repeat:
  - 6.270538398790826
  - 9.05744435380897
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 56
      - 62
      - 101
      accent:
      - 25
      - 52
      - 103
      text: null
      seed: 26338343991391133
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 248
      - 240
      - 148
      accent:
      - 79
      - 36
      - 208
      text: null
      seed: 1601664958555675443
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
  ambient: 0.6209065308526608
  diffuse: 0.5974408154336633
  direction:
  - 0.5319548792990911
  - 0.27210921538553245
  - -1.0
  gain: 0.6096140748869722
objects:
- id: o0
  type: spoon
  at:
  - 0.8412116167432394
  - 0.44722574851406044
  yaw_deg: 19.589973340601418
  pictogram:
    task: eat
    size: 0.050478030858867574
    facing_deg: 207.82364817047554
    height: null
    tilt_deg: 2.5191630852471203
- id: o1
  type: book
  at:
  - 0.8310295135555319
  - -0.2935179795364108
  yaw_deg: -18.6862038889976
  pictogram:
    task: place
    size: 0.06093606169898097
    facing_deg: 165.1034984750027
    height: null
    tilt_deg: 9.593137461240708
- id: o2
  type: cup-red
  at:
  - 0.44849182044936875
  - -0.4551280115752363
  yaw_deg: 27.218289658155832
  pictogram:
    task: hand-over
    size: 0.06914597163220472
    facing_deg: 156.63390781421435
    height: null
    tilt_deg: 14.841954530870364
- id: o3
  type: spoon
  at:
  - 0.5999965661208645
  - -0.2611372613593197
  yaw_deg: -23.97277784989308
  pictogram:
    task: place
    size: 0.06929700069709907
    facing_deg: 197.16331632018557
    height: null
    tilt_deg: 11.465120492816329
- id: o4
  type: cup-red
  at:
  - 0.49299809908235204
  - -0.014548442251962168
  yaw_deg: -16.68003038518208
  pictogram:
    task: drink
    size: 0.05409614700123519
    facing_deg: 174.19826398500575
    height: null
    tilt_deg: 8.332848795498577
- id: o5
  type: hairbrush
  at:
  - 0.8752355573071557
  - 0.02639732588247883
  yaw_deg: 27.843093583663673
  pictogram:
    task: scratch
    size: 0.04936081440725256
    facing_deg: 150.81422035257378
    height: null
    tilt_deg: 9.789624982209686
- id: o6
  type: fork
  at:
  - 0.5655129795809019
  - 0.2632657847630281
  yaw_deg: -29.5285574313144
  pictogram:
    task: eat
    size: 0.06440722658104817
    facing_deg: 165.73063207914623
    height: null
    tilt_deg: 7.5577974874779486
- id: o7
  type: fork
  at:
  - 0.7361265856941676
  - 0.1962417505370338
  yaw_deg: -17.551293342746604
  pictogram:
    task: pick
    size: 0.05291292888302301
    facing_deg: 152.79893236281995
    height: null
    tilt_deg: 5.685440925635015
