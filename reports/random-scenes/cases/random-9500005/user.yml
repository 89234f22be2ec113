table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 4.095194266445507
  - 5.915280607087954
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 132
      - 80
      - 60
      accent:
      - 220
      - 137
      - 44
      text: null
      seed: 12355422773363082215
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 129
      - 119
      - 164
      accent:
      - 202
      - 85
      - 233
      text: null
      seed: 8535738881970984295
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.30072361679336196
  diffuse: 0.4150616668718644
  direction:
  - -0.3528237108607144
  - 0.5780744718114388
  - -1.0
  gain: 0.7603854823925633
objects:
- id: o0
  type: book
  at:
  - 0.4403626735297136
  - -0.42216436098668614
  yaw_deg: -23.949271036559296
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.8222880401154555
  - -0.10512364408784514
  yaw_deg: -20.119007447739307
  pictogram:
    task: place
    size: 0.045222453600398595
    facing_deg: 200.02422094967767
    height: null
    tilt_deg: 13.676058882713358
- id: o2
  type: tea-box
  at:
  - 0.592087948243652
  - 0.24447986051937243
  yaw_deg: 0.9876519116900475
  pictogram:
    task: place
    size: 0.04939508019460008
    facing_deg: 147.5514620653291
    height: null
    tilt_deg: 13.178984582360687
- id: o3
  type: tea-box
  at:
  - 0.9155931433168454
  - 0.051946330787730505
  yaw_deg: 25.68405388629489
  pictogram:
    task: pick
    size: 0.04896407340212609
    facing_deg: 212.83421237187994
    height: null
    tilt_deg: 5.155367642091413
- id: o4
  type: fork
  at:
  - 0.6287078217348577
  - -0.060047718365042885
  yaw_deg: 21.17874654904906
  pictogram:
    task: place
    size: 0.04977406497010913
    facing_deg: 153.55653259571068
    height: null
    tilt_deg: 3.2215920425302746
- id: o5
  type: bottle-water
  at:
  - 0.3606463969819768
  - -0.15805777251088698
  yaw_deg: 13.597362159756528
  pictogram:
    task: pick
    size: 0.050435268118309756
    facing_deg: 147.70668604467733
    height: null
    tilt_deg: 3.1874354577663544
