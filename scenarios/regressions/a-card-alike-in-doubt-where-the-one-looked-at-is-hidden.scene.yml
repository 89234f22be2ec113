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
  - 5.683987572326721
  - 8.210204271138597
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 138
      - 243
      - 23
      accent:
      - 33
      - 27
      - 176
      text: null
      seed: 4307541991510651888
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 234
      - 154
      - 133
      accent:
      - 78
      - 212
      - 49
      text: null
      seed: 6863658416416065055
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
  ambient: 0.3508828264441541
  diffuse: 0.4246164548511477
  direction:
  - 0.2927188020272271
  - -0.6944297629320432
  - -1.0
  gain: 0.7450543364582677
objects:
- id: o0
  type: plate
  at:
  - 0.5357830764595343
  - 0.017141043357039098
  yaw_deg: 5.909949356535037
  pictogram:
    task: place
    size: 0.06307434187408098
    facing_deg: 156.74112363531856
    height: null
    tilt_deg: 13.238090492670267
- id: o1
  type: spoon
  at:
  - 0.6219922299881921
  - -0.37804518281588
  yaw_deg: -26.312809685184305
  pictogram:
    task: place
    size: 0.06747484275814157
    facing_deg: 166.25782739981992
    height: null
    tilt_deg: 18.320275796050023
- id: o2
  type: tea-box
  at:
  - 0.738003466342833
  - -0.013002461684373757
  yaw_deg: 6.4941874534304205
  pictogram:
    task: hand-over
    size: 0.06472400142813879
    facing_deg: 166.42694123278437
    height: null
    tilt_deg: 17.343756150599866
