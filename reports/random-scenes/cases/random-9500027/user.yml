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
      - 71
      - 120
      - 99
      accent:
      - 168
      - 124
      - 68
      text: null
      seed: 16298047453898299781
  repeat:
  - 2.957685024206871
  - 4.272211701632147
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 20
      - 224
      - 115
      accent:
      - 222
      - 228
      - 125
      text: null
      seed: 8559348020358972545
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
  ambient: 0.33179786564302916
  diffuse: 0.30451309201197757
  direction:
  - 0.7202802121095413
  - 0.3028550893019273
  - -1.0
  gain: 0.7651779373897184
objects:
- id: o0
  type: lamp
  at:
  - 0.7930706386475604
  - 0.1744305600690093
  yaw_deg: 19.043593791606966
  pictogram: null
- id: o1
  type: fork
  at:
  - 0.6320638781512541
  - -0.33728853396281616
  yaw_deg: -24.264620895304763
  pictogram:
    task: pick
    size: 0.04957645269896277
    facing_deg: 165.49727331536488
    height: null
    tilt_deg: 8.15783522674633
- id: o2
  type: mug-white
  at:
  - 0.7044780699499321
  - -0.01868271074470931
  yaw_deg: -29.129981251193882
  pictogram:
    task: pick
    size: 0.06942575845874115
    facing_deg: 198.96054963005324
    height: null
    tilt_deg: 0.9051448710952714
- id: o3
  type: plate
  at:
  - 0.3891487854899143
  - -0.43115217274289147
  yaw_deg: -28.16985515513928
  pictogram: null
- id: o4
  type: plate
  at:
  - 0.411915147072787
  - 0.07148349397897062
  yaw_deg: 12.042292071693879
  pictogram:
    task: eat
    size: 0.05135064970520193
    facing_deg: 165.65443213198498
    height: null
    tilt_deg: 13.56625513547507
