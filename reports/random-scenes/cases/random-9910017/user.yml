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
      - 146
      - 36
      - 227
      accent:
      - 47
      - 241
      - 210
      text: null
      seed: 14558334272055943013
  repeat:
  - 6.661506996844226
  - 9.622176773219437
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 196
      - 224
      - 64
      accent:
      - 132
      - 31
      - 190
      text: null
      seed: 10745265859577876187
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5202319524691117
  diffuse: 0.8411882062044235
  direction:
  - 0.27106229257363457
  - 0.04510829945593886
  - -1.0
  gain: 0.5342984197625522
objects:
- id: o0
  type: hairbrush
  at:
  - 0.8422335459980316
  - 0.2965088122960981
  yaw_deg: 0.6606371505590687
  pictogram:
    task: pick
    size: 0.0462312870913284
    facing_deg: 210.5374130246102
    height: null
    tilt_deg: 16.88323871359949
- id: o1
  type: book
  at:
  - 0.634819772811383
  - 0.19282477189846123
  yaw_deg: -10.269558721950155
  pictogram:
    task: hand-over
    size: 0.06109798576131151
    facing_deg: 152.11594864324985
    height: null
    tilt_deg: 6.5183477048081295
- id: o2
  type: fork
  at:
  - 0.619137248509305
  - -0.12235507975982447
  yaw_deg: -12.963834526124835
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.7913631501969637
  - -0.2388858833875093
  yaw_deg: -7.072751488339364
  pictogram: null
