table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 186
      - 58
      - 36
      accent:
      - 112
      - 203
      - 122
      text: null
      seed: 11660912990240777636
  repeat:
  - 5.5269181582063975
  - 7.983326228520352
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 145
      - 121
      - 200
      accent:
      - 58
      - 94
      - 196
      text: null
      seed: 1772608279345784656
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.2968614785097883
  diffuse: 0.5820224995482872
  direction:
  - 0.7272113812555361
  - 0.39159882548730596
  - -1.0
  gain: 0.8246381839254348
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.8533107674617714
  - 0.3804807059691777
  yaw_deg: -8.43462419214736
  pictogram:
    task: hand-over
    size: 0.05044644535828003
    facing_deg: 179.37418067327496
    height: null
    tilt_deg: 9.532345383761838
- id: o1
  type: lamp
  at:
  - 0.6500770728873094
  - 0.18338527031221974
  yaw_deg: -0.4455038380855427
  pictogram:
    task: switch-light
    size: 0.059366083428756725
    facing_deg: 189.13635300792248
    height: null
    tilt_deg: 5.4423176219034675
- id: o2
  type: bottle-water
  at:
  - 0.348304579315183
  - 0.4111985500097397
  yaw_deg: 20.669592461037595
  pictogram:
    task: hand-over
    size: 0.05566430366081758
    facing_deg: 152.05165213807544
    height: null
    tilt_deg: 18.26800682068537
- id: o3
  type: mug-white
  at:
  - 0.34586542076947663
  - 0.061462752725896234
  yaw_deg: -16.01211623125795
  pictogram:
    task: place
    size: 0.05722182849681505
    facing_deg: 188.81250781632022
    height: null
    tilt_deg: 19.88598191333217
- id: o4
  type: apple
  at:
  - 0.7135672719608257
  - -0.12917272354879547
  yaw_deg: -1.9868342786989714
  pictogram: null
