table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 8.42802762585743
  - 12.173817681794066
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 40
      - 186
      - 35
      accent:
      - 212
      - 39
      - 213
      text: null
      seed: 17995611231410172379
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 78
      - 182
      - 194
      accent:
      - 161
      - 67
      - 108
      text: null
      seed: 5278535708006127055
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
  ambient: 0.3217120337840401
  diffuse: 0.6630756149965775
  direction:
  - 0.46948695686088127
  - 0.6903616659703393
  - -1.0
  gain: 1.325875653138516
objects:
- id: o0
  type: fork
  at:
  - 0.7098395872245666
  - -0.45482006649195583
  yaw_deg: -1.6617106851395604
  pictogram:
    task: pick
    size: 0.061244407247662266
    facing_deg: 157.77079255540613
    height: null
    tilt_deg: 3.2760098030366214
- id: o1
  type: mug-blue
  at:
  - 0.7281233084188015
  - 0.38618052534388403
  yaw_deg: 15.685155254216802
  pictogram:
    task: pick
    size: 0.06206277532551206
    facing_deg: 175.46906025952242
    height: null
    tilt_deg: 2.9800808496763143
- id: o2
  type: apple
  at:
  - 0.6086453317557275
  - 0.10567689584073953
  yaw_deg: 0.7651703374068077
  pictogram: null
- id: o3
  type: hairbrush
  at:
  - 0.8664503580210121
  - -0.1396426493827696
  yaw_deg: -7.390866104548731
  pictogram:
    task: place
    size: 0.046137968518980305
    facing_deg: 185.0877655073686
    height: null
    tilt_deg: 0.7055694842755145
- id: o4
  type: hairbrush
  at:
  - 0.4281295115663343
  - 0.4236672246985032
  yaw_deg: -25.236333633421868
  pictogram:
    task: pick
    size: 0.05989532766663851
    facing_deg: 152.4639072373321
    height: null
    tilt_deg: 7.378538740663747
- id: o5
  type: mug-white
  at:
  - 0.4197532727928744
  - -0.2891203544947281
  yaw_deg: -28.892918116277635
  pictogram: null
