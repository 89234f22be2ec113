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
      - 204
      - 238
      - 188
      accent:
      - 134
      - 131
      - 88
      text: null
      seed: 12401350473985416170
  repeat:
  - 6.48700693859446
  - 9.370121133525332
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 159
      - 212
      - 58
      accent:
      - 214
      - 106
      - 96
      text: null
      seed: 11467537394125716722
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.40977019614813703
  diffuse: 0.38250977326906677
  direction:
  - -0.1500238903986567
  - -0.4687931759089267
  - -1.0
  gain: 0.8616183911882787
objects:
- id: o0
  type: apple
  at:
  - 0.7488488826439341
  - 0.2665864208885341
  yaw_deg: -2.2941733248349507
  pictogram: null
- id: o1
  type: lamp
  at:
  - 0.4689181891930725
  - -0.16546999331940482
  yaw_deg: 7.8334906558098965
  pictogram:
    task: switch-light
    size: 0.05338406461735403
    facing_deg: 190.07822541382495
    height: null
    tilt_deg: 12.181893444921158
- id: o2
  type: book
  at:
  - 0.6931150617983134
  - 0.05633034961256955
  yaw_deg: 16.722451617908334
  pictogram:
    task: hand-over
    size: 0.0669880550954121
    facing_deg: 190.76596960009817
    height: null
    tilt_deg: 2.4689356421890674
- id: o3
  type: bottle-juice
  at:
  - 0.39503453195694216
  - 0.37147305299081634
  yaw_deg: 29.478886360616563
  pictogram:
    task: place
    size: 0.042325510025325294
    facing_deg: 176.690135963725
    height: null
    tilt_deg: 0.6787213344765508
- id: o4
  type: fork
  at:
  - 0.5156986463120518
  - 0.23553966624759248
  yaw_deg: -7.960491037049145
  pictogram:
    task: place
    size: 0.044480950484052866
    facing_deg: 207.96402361923407
    height: null
    tilt_deg: 16.300485095129712
- id: o5
  type: bottle-water
  at:
  - 0.7148805413903607
  - -0.22424735386098701
  yaw_deg: -21.822835443245552
  pictogram: null
- id: o6
  type: book
  at:
  - 0.5878678325017072
  - -0.34078016758860746
  yaw_deg: -4.1873629373158785
  pictogram:
    task: place
    size: 0.061102801363941014
    facing_deg: 159.42687361271976
    height: null
    tilt_deg: 10.649377443259183
