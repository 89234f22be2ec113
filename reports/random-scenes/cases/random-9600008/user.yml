table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:messi5.jpg
      crop: null
  repeat:
  - 7.162487362870744
  - 10.345815079702184
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 178
      - 88
      - 118
      accent:
      - 42
      - 219
      - 41
      text: null
      seed: 7681511103270243427
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 247
      - 220
      - 110
      accent:
      - 32
      - 135
      - 27
      text: null
      seed: 6397683394700569437
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3679762252709207
  diffuse: 0.4135580868543751
  direction:
  - 0.7820196161714528
  - -0.7344859298914586
  - -1.0
  gain: 0.40505711585977416
objects:
- id: o0
  type: cup-red
  at:
  - 0.5175918781616144
  - 0.08619002898922297
  yaw_deg: 29.56195575130382
  pictogram:
    task: drink
    size: 0.047071159214362404
    facing_deg: 199.94483279342896
    height: null
    tilt_deg: 18.462640443276612
- id: o1
  type: spoon
  at:
  - 0.3283396389071571
  - 0.3677307177492688
  yaw_deg: 1.2274268930187517
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.8649089175573177
  - -0.4389131670928816
  yaw_deg: 11.302462116990121
  pictogram:
    task: switch-light
    size: 0.058077861267870956
    facing_deg: 160.45838594153463
    height: null
    tilt_deg: 17.977650352193656
- id: o3
  type: bottle-juice
  at:
  - 0.8212059931014781
  - 0.11329823651959803
  yaw_deg: -10.167687753817596
  pictogram:
    task: pick
    size: 0.052557461574750705
    facing_deg: 161.21778502659674
    height: null
    tilt_deg: 1.6957991162673114
- id: o4
  type: mug-blue
  at:
  - 0.643832638986581
  - 0.20259337397927377
  yaw_deg: -26.396661555252123
  pictogram:
    task: pick
    size: 0.04383756659040111
    facing_deg: 201.2249190799616
    height: null
    tilt_deg: 10.54750949132961
- id: o5
  type: hairbrush
  at:
  - 0.789256023444965
  - 0.2966641029934645
  yaw_deg: 9.306247128271224
  pictogram:
    task: place
    size: 0.0447757146921111
    facing_deg: 208.8049434811826
    height: null
    tilt_deg: 16.539040511094917
- id: o6
  type: fork
  at:
  - 0.7502874238498277
  - -0.1728125011721481
  yaw_deg: 6.133697602340902
  pictogram:
    task: place
    size: 0.04798621714513144
    facing_deg: 200.9638735182378
    height: null
    tilt_deg: 13.308218078390915
