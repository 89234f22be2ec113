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
  - 2.0875140175604763
  - 3.0152980253651323
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 149
      - 186
      - 231
      accent:
      - 63
      - 194
      - 84
      text: null
      seed: 6217555721472280579
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 222
      - 210
      - 117
      accent:
      - 249
      - 72
      - 74
      text: null
      seed: 7846360257247830232
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6969296073538356
  diffuse: 0.5455812803054441
  direction:
  - 0.20637334877810387
  - 0.3468753827249358
  - -1.0
  gain: 0.9817306013179614
objects:
- id: o0
  type: plate
  at:
  - 0.4605933498813306
  - 0.04610769213101458
  yaw_deg: 1.832110041503256
  pictogram:
    task: place
    size: 0.05680281245862272
    facing_deg: 194.2053906776211
    height: null
    tilt_deg: 12.84055753543154
- id: o1
  type: spoon
  at:
  - 0.3941811456646305
  - -0.3181683417141183
  yaw_deg: 10.37640011272537
  pictogram:
    task: scratch
    size: 0.0591334056282228
    facing_deg: 149.91334074203078
    height: null
    tilt_deg: 4.639932293822038
- id: o2
  type: mug-blue
  at:
  - 0.5778333409371988
  - -0.3705282868601965
  yaw_deg: -7.672540210036111
  pictogram:
    task: scratch
    size: 0.058484257244764415
    facing_deg: 164.41655062221906
    height: null
    tilt_deg: 18.710485963827473
- id: o3
  type: plate
  at:
  - 0.5007694000429673
  - 0.24595748652593566
  yaw_deg: 24.355372625376866
  pictogram:
    task: eat
    size: 0.05072098644633647
    facing_deg: 185.63374648021087
    height: null
    tilt_deg: 14.625873717404207
- id: o4
  type: lamp
  at:
  - 0.8130042360622368
  - 0.06736628622961822
  yaw_deg: -9.865746631547346
  pictogram:
    task: pick
    size: 0.04543203740635049
    facing_deg: 211.58064483572875
    height: null
    tilt_deg: 11.94344312078277
- id: o5
  type: plate
  at:
  - 0.7351164629755383
  - -0.2841662656376182
  yaw_deg: 0.9991088102406493
  pictogram: null
