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
      - 242
      - 137
      - 120
      accent:
      - 157
      - 122
      - 186
      text: null
      seed: 2894421822788528616
  repeat:
  - 4.388366175355523
  - 6.3387511421802
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 30
      - 73
      - 146
      accent:
      - 208
      - 198
      - 93
      text: null
      seed: 49094351673112598
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5338661815540824
  diffuse: 0.6081483716445459
  direction:
  - 0.009859075258860317
  - 0.34173895135708854
  - -1.0
  gain: 0.6164016237016193
objects:
- id: o0
  type: mug-blue
  at:
  - 0.5223591634351105
  - -0.2229086904322252
  yaw_deg: -13.058743056804115
  pictogram:
    task: drink
    size: 0.05091458729048179
    facing_deg: 147.6612152902273
    height: null
    tilt_deg: 3.7557146196396696
- id: o1
  type: spoon
  at:
  - 0.42499376447830295
  - 0.3173395228981153
  yaw_deg: 6.639149299617237
  pictogram:
    task: place
    size: 0.04088814952396457
    facing_deg: 180.5209788833856
    height: null
    tilt_deg: 17.858377593510237
- id: o2
  type: bottle-water
  at:
  - 0.7210276403309858
  - 0.2745777621427003
  yaw_deg: 0.7153664134283524
  pictogram:
    task: pick
    size: 0.0638222750690044
    facing_deg: 209.97099000005218
    height: null
    tilt_deg: 10.459832063597858
- id: o3
  type: tea-box
  at:
  - 0.7221506799807558
  - -0.3818781557425225
  yaw_deg: 12.29156327907458
  pictogram:
    task: pick
    size: 0.047714008788292635
    facing_deg: 201.9896539277969
    height: null
    tilt_deg: 17.408373413616903
- id: o4
  type: lamp
  at:
  - 0.46402810344360934
  - 0.15486361435475804
  yaw_deg: 15.303644873584254
  pictogram:
    task: switch-light
    size: 0.052514090731440685
    facing_deg: 154.96776036931382
    height: null
    tilt_deg: 18.878442642625362
- id: o5
  type: tea-box
  at:
  - 0.6767757804200707
  - 0.060560963640076265
  yaw_deg: -28.238540537368205
  pictogram: null
