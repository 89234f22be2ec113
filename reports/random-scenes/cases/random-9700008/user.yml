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
  - 8.272483696552065
  - 11.949143117241873
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 213
      - 86
      - 82
      accent:
      - 162
      - 225
      - 89
      text: null
      seed: 2412075919407660366
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 61
      - 108
      - 68
      accent:
      - 129
      - 224
      - 193
      text: null
      seed: 16385993908133747902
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
  ambient: 0.7118768836095746
  diffuse: 0.40348351767194873
  direction:
  - -0.7435812927879795
  - 0.042036545655552926
  - -1.0
  gain: 0.9368957709712066
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.9156113311170404
  - 0.10593755335427134
  yaw_deg: -18.146246221713685
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.5530697788034612
  - 0.203464751847942
  yaw_deg: 2.2069075502002846
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.8150728014177577
  - 0.4066577714285986
  yaw_deg: -12.07830168863228
  pictogram:
    task: hand-over
    size: 0.06320594386188728
    facing_deg: 175.74453199402265
    height: null
    tilt_deg: 13.29534725450598
- id: o3
  type: fork
  at:
  - 0.8904834041919852
  - -0.403393634561944
  yaw_deg: 0.1217787403139603
  pictogram:
    task: eat
    size: 0.05314717503901419
    facing_deg: 199.1312311301358
    height: null
    tilt_deg: 16.435638996879884
- id: o4
  type: lamp
  at:
  - 0.6427501136649235
  - 0.35525685835812165
  yaw_deg: -9.943180160145818
  pictogram: null
- id: o5
  type: book
  at:
  - 0.3292105986356612
  - -0.27542004215665566
  yaw_deg: -21.903532197613412
  pictogram:
    task: hand-over
    size: 0.059980594296322506
    facing_deg: 154.29003757454603
    height: null
    tilt_deg: 16.61551288472788
