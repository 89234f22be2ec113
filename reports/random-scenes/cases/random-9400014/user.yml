table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 3.4350803768448444
  - 4.9617827665536645
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 29
      - 149
      - 171
      accent:
      - 71
      - 238
      - 28
      text: null
      seed: 8392019224232453338
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 75
      - 240
      - 183
      accent:
      - 22
      - 116
      - 137
      text: null
      seed: 4092022691722458238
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
  ambient: 0.45332764525391134
  diffuse: 0.6412351404958538
  direction:
  - -0.40885076970419054
  - -0.44609284085783474
  - -1.0
  gain: 0.6480483124328628
objects:
- id: o0
  type: hairbrush
  at:
  - 0.5123730242161406
  - 0.18097919309543864
  yaw_deg: -15.04120193530901
  pictogram:
    task: pick
    size: 0.051205222866134124
    facing_deg: 196.32700250154687
    height: null
    tilt_deg: 11.8778809093536
- id: o1
  type: apple
  at:
  - 0.8100137105414693
  - 0.3827972255278697
  yaw_deg: 19.793827584930902
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.6232944495654406
  - 0.32524924932818555
  yaw_deg: -10.537237622993501
  pictogram:
    task: place
    size: 0.056008111899577495
    facing_deg: 207.219167349072
    height: null
    tilt_deg: 11.096898669212978
- id: o3
  type: plate
  at:
  - 0.657998967117483
  - -0.1995628164677603
  yaw_deg: 15.223190885223119
  pictogram: null
