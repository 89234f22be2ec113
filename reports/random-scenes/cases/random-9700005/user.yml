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
      - 184
      - 21
      - 217
      accent:
      - 93
      - 183
      - 231
      text: null
      seed: 986489084827938982
  repeat:
  - 7.5514732825411865
  - 10.907683630337269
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
      kind: speckle
      base:
      - 199
      - 109
      - 204
      accent:
      - 34
      - 77
      - 87
      text: null
      seed: 10849080288959474777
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
  ambient: 0.4632129747900957
  diffuse: 0.6853279917840338
  direction:
  - 0.6426590313473017
  - 0.23491331597567244
  - -1.0
  gain: 0.9703312340626209
objects:
- id: o0
  type: tea-box
  at:
  - 0.5205296096012635
  - -0.15721016484694675
  yaw_deg: 6.658298497670728
  pictogram:
    task: hand-over
    size: 0.06084963433427293
    facing_deg: 168.4692601001075
    height: null
    tilt_deg: 3.0526659903211772
- id: o1
  type: hairbrush
  at:
  - 0.6196833741262346
  - -0.0029307045655323273
  yaw_deg: 20.168335803088688
  pictogram:
    task: brush
    size: 0.05474241832191368
    facing_deg: 176.38082234463204
    height: null
    tilt_deg: 8.100915073985902
- id: o2
  type: tea-box
  at:
  - 0.4465310590009158
  - 0.36236176052875835
  yaw_deg: -14.64097071095198
  pictogram: null
- id: o3
  type: book
  at:
  - 0.862441885587002
  - 0.3941476968594
  yaw_deg: 16.711378735100794
  pictogram:
    task: pick
    size: 0.047231441320714336
    facing_deg: 209.8741666298217
    height: null
    tilt_deg: 11.476554493583713
- id: o4
  type: bottle-water
  at:
  - 0.8090646338962386
  - -0.1255688641618756
  yaw_deg: -1.9940092540665724
  pictogram:
    task: pick
    size: 0.05911866336736473
    facing_deg: 172.00784188681476
    height: null
    tilt_deg: 13.63281610027244
- id: o5
  type: apple
  at:
  - 0.32904491645818357
  - -0.022549148295017307
  yaw_deg: -3.891762835761604
  pictogram: null
