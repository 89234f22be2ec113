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
      - 229
      - 116
      - 140
      accent:
      - 86
      - 182
      - 216
      text: null
      seed: 9740444409070673924
  repeat:
  - 9.392164945803383
  - 13.566460477271553
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 226
      - 151
      - 239
      accent:
      - 31
      - 64
      - 185
      text: null
      seed: 13076719617081374049
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.48342506823279546
  diffuse: 0.7242670695688445
  direction:
  - -0.10395287954307264
  - -0.7194857394582524
  - -1.0
  gain: 1.5388570919911375
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.49219944701479035
  - 0.38304719807497495
  yaw_deg: -7.497703509405472
  pictogram:
    task: place
    size: 0.046874471988480576
    facing_deg: 212.84065518058867
    height: null
    tilt_deg: 6.768705070994616
- id: o1
  type: mug-blue
  at:
  - 0.3855151194355503
  - -0.15623205278155378
  yaw_deg: 12.670318491333646
  pictogram:
    task: drink
    size: 0.056844842471190524
    facing_deg: 209.85641750160278
    height: null
    tilt_deg: 5.528898687132862
- id: o2
  type: bottle-juice
  at:
  - 0.5251045329182008
  - 0.09783578615218769
  yaw_deg: -13.662337517763817
  pictogram: null
- id: o3
  type: fork
  at:
  - 0.8153403755836701
  - 0.04435623453167939
  yaw_deg: -9.391200055851321
  pictogram:
    task: place
    size: 0.05089295571559908
    facing_deg: 193.7245311675973
    height: null
    tilt_deg: 0.20728313841452906
- id: o4
  type: apple
  at:
  - 0.4922292245729316
  - -0.44430246013242974
  yaw_deg: -19.236043573783807
  pictogram: null
- id: o5
  type: lamp
  at:
  - 0.33831036419022825
  - -0.3686853434924955
  yaw_deg: 23.554556554586753
  pictogram:
    task: switch-light
    size: 0.042330860273874935
    facing_deg: 202.78759893644474
    height: null
    tilt_deg: 19.767939462401273
- id: o6
  type: apple
  at:
  - 0.9092336757379769
  - 0.18372225316553062
  yaw_deg: -14.026972712959513
  pictogram: null
- id: o7
  type: tea-box
  at:
  - 0.6872357215226311
  - 0.40860311471814836
  yaw_deg: -16.93816060691887
  pictogram:
    task: place
    size: 0.05040241303413403
    facing_deg: 198.80760010751385
    height: null
    tilt_deg: 12.541447072840274
