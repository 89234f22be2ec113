table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 5.228211774150575
  - 7.55186145155083
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 143
      - 157
      - 238
      accent:
      - 151
      - 48
      - 23
      text: null
      seed: 11835558206910604945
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
  ambient: 0.5442903504483213
  diffuse: 0.40446897742207105
  direction:
  - -0.6767379529688384
  - -0.4622481683645326
  - -1.0
  gain: 0.7789485786259502
objects:
- id: o0
  type: mug-blue
  at:
  - 0.7321587278676243
  - -0.44173892638818
  yaw_deg: 17.70471804023115
  pictogram:
    task: drink
    size: 0.04342961654602729
    facing_deg: 160.21894146057556
    height: null
    tilt_deg: 5.306661780298092
- id: o1
  type: bottle-juice
  at:
  - 0.5587105805746058
  - -0.1180788623240682
  yaw_deg: 11.170571747122231
  pictogram:
    task: pick
    size: 0.06140294008206807
    facing_deg: 165.50498212629373
    height: null
    tilt_deg: 5.552902668564088
- id: o2
  type: bottle-water
  at:
  - 0.474118502326734
  - 0.01845411574193454
  yaw_deg: 19.139816880208706
  pictogram:
    task: pick
    size: 0.04059547692309986
    facing_deg: 199.11740127263113
    height: null
    tilt_deg: 3.6613546536027997
