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
  - 3.4251774870005036
  - 4.94747859233406
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 217
      - 71
      - 149
      accent:
      - 196
      - 69
      - 87
      text: null
      seed: 225207382900645219
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3668104966417723
  diffuse: 0.7395289904020707
  direction:
  - 0.5820530595046418
  - 0.7672948940270528
  - -1.0
  gain: 1.0351966614653325
objects:
- id: o0
  type: spoon
  at:
  - 0.835510644245731
  - -0.4487128042484172
  yaw_deg: 26.066386903919323
  pictogram:
    task: eat
    size: 0.04517868544709968
    facing_deg: 157.01213740023286
    height: null
    tilt_deg: 15.35434214688038
- id: o1
  type: bottle-juice
  at:
  - 0.4339572658916143
  - 0.12180812857053613
  yaw_deg: -2.0259148073108335
  pictogram:
    task: pick
    size: 0.0423712567478271
    facing_deg: 192.07104879707197
    height: null
    tilt_deg: 5.415148517548487
- id: o2
  type: lamp
  at:
  - 0.6724217199761345
  - -0.257059114584987
  yaw_deg: -27.797690392825277
  pictogram:
    task: switch-light
    size: 0.062062414626359294
    facing_deg: 201.7358026976459
    height: null
    tilt_deg: 19.95104783583839
- id: o3
  type: mug-blue
  at:
  - 0.7156114131641441
  - 0.22443161301380077
  yaw_deg: -9.916405790383681
  pictogram:
    task: hand-over
    size: 0.04511917675944219
    facing_deg: 207.7017407942841
    height: null
    tilt_deg: 3.52115614789426
- id: o4
  type: apple
  at:
  - 0.8837850987041056
  - 0.36885742181435827
  yaw_deg: 25.696734662054425
  pictogram: null
- id: o5
  type: mug-white
  at:
  - 0.40541984812012016
  - -0.27452969537938837
  yaw_deg: 5.168122810333642
  pictogram:
    task: place
    size: 0.044498756279194904
    facing_deg: 163.50270444429717
    height: null
    tilt_deg: 2.6780139963385308
- id: o6
  type: tea-box
  at:
  - 0.9025321009860423
  - -0.2588630362350561
  yaw_deg: -28.143075101626422
  pictogram:
    task: hand-over
    size: 0.041913988614187485
    facing_deg: 166.07794554809703
    height: null
    tilt_deg: 6.375660572013517
