table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 7.633393434560999
  - 11.026012738810332
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 28
      - 177
      - 129
      accent:
      - 41
      - 51
      - 136
      text: null
      seed: 9440422982488379164
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 142
      - 241
      - 228
      accent:
      - 102
      - 78
      - 169
      text: null
      seed: 7550347894162459039
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.33973578869027454
  diffuse: 0.457860292364084
  direction:
  - 0.3817341928808837
  - 0.17830498982893417
  - -1.0
  gain: 0.6748784904954901
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.7467823217903904
  - -0.035825672513517405
  yaw_deg: -12.642984017745029
  pictogram:
    task: place
    size: 0.0646607084138654
    facing_deg: 179.97821980347135
    height: null
    tilt_deg: 0.09369063017281132
- id: o1
  type: cup-red
  at:
  - 0.40230570350601647
  - -0.36555964178153444
  yaw_deg: -15.874521406501131
  pictogram: null
- id: o2
  type: hairbrush
  at:
  - 0.5214088783567585
  - 0.19129880291641302
  yaw_deg: -18.759841813078477
  pictogram:
    task: place
    size: 0.05840098596386149
    facing_deg: 201.74270893756403
    height: null
    tilt_deg: 8.66827369188953
- id: o3
  type: bottle-water
  at:
  - 0.3347448906259508
  - 0.19759049169251935
  yaw_deg: 0.38923927655970303
  pictogram:
    task: place
    size: 0.04955185559106
    facing_deg: 205.0080881989967
    height: null
    tilt_deg: 1.751497804309139
- id: o4
  type: tea-box
  at:
  - 0.7713079011843118
  - -0.21682521819810996
  yaw_deg: -11.993808905230509
  pictogram:
    task: pick
    size: 0.056652856520139475
    facing_deg: 171.70402999445105
    height: null
    tilt_deg: 2.648939240545447
