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
      - 120
      - 198
      - 178
      accent:
      - 96
      - 131
      - 192
      text: null
      seed: 9393808968676152063
  repeat:
  - 7.371089829391215
  - 10.647129753565087
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 182
      - 90
      - 192
      accent:
      - 226
      - 62
      - 210
      text: null
      seed: 17173128132857563184
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 83
      - 159
      - 123
      accent:
      - 249
      - 53
      - 161
      text: null
      seed: 7946172335938016482
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.548911421054993
  diffuse: 0.39858561842769835
  direction:
  - 0.23911969037229253
  - -0.42693861566213587
  - -1.0
  gain: 0.8544680720716525
objects:
- id: o0
  type: mug-blue
  at:
  - 0.6369649953075537
  - -0.18351336702177565
  yaw_deg: -26.994571949831176
  pictogram:
    task: hand-over
    size: 0.04602074512634817
    facing_deg: 210.5318473375272
    height: null
    tilt_deg: 9.589246519668517
- id: o1
  type: bottle-water
  at:
  - 0.36709504190615755
  - 0.1307232620456393
  yaw_deg: -10.37746255765111
  pictogram:
    task: hand-over
    size: 0.047979332420406945
    facing_deg: 182.36751295661236
    height: null
    tilt_deg: 0.4784741663166381
- id: o2
  type: plate
  at:
  - 0.6414318288736179
  - 0.10596794721686012
  yaw_deg: -5.559936938025093
  pictogram:
    task: pick
    size: 0.06759966069697916
    facing_deg: 194.79382701755776
    height: null
    tilt_deg: 17.628868111756788
- id: o3
  type: lamp
  at:
  - 0.6600842276304532
  - 0.386540503156448
  yaw_deg: 0.6381462967474185
  pictogram:
    task: switch-light
    size: 0.06571500433466498
    facing_deg: 151.48020102944352
    height: null
    tilt_deg: 8.433647774865527
- id: o4
  type: mug-white
  at:
  - 0.8407588661323344
  - -0.07787733751883358
  yaw_deg: 12.860333333725393
  pictogram:
    task: place
    size: 0.04669894346971608
    facing_deg: 176.3633402449923
    height: null
    tilt_deg: 13.729445065196408
- id: o5
  type: tea-box
  at:
  - 0.4699627754739076
  - -0.06374488104529151
  yaw_deg: -6.802376209588331
  pictogram: null
