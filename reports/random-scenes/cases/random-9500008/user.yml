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
  - 8.441497249326433
  - 12.193273804582626
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 109
      - 143
      - 152
      accent:
      - 247
      - 134
      - 173
      text: null
      seed: 6726226046414109936
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 213
      - 215
      - 138
      accent:
      - 199
      - 171
      - 39
      text: null
      seed: 17483709204018105391
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3869390406552975
  diffuse: 0.6574356034530672
  direction:
  - 0.7290871271719652
  - 0.3843361347589749
  - -1.0
  gain: 0.9451742514474218
objects:
- id: o0
  type: bottle-water
  at:
  - 0.8615729755320432
  - 0.30700711081426485
  yaw_deg: 20.191346671351646
  pictogram:
    task: hand-over
    size: 0.057028580342536335
    facing_deg: 202.3620715834925
    height: null
    tilt_deg: 4.540410000690822
- id: o1
  type: bottle-water
  at:
  - 0.7243119600156046
  - -0.0774922698019247
  yaw_deg: 29.424974452402964
  pictogram:
    task: pick
    size: 0.06180159870283089
    facing_deg: 172.58402939264133
    height: null
    tilt_deg: 15.776568709562202
- id: o2
  type: hairbrush
  at:
  - 0.8726280796217174
  - -0.30167146767677944
  yaw_deg: 16.547011757016556
  pictogram:
    task: pick
    size: 0.05551637711082482
    facing_deg: 161.2419766795939
    height: null
    tilt_deg: 11.060665162490363
- id: o3
  type: fork
  at:
  - 0.5123129147868817
  - 0.18636205466477593
  yaw_deg: 13.279219459205777
  pictogram:
    task: eat
    size: 0.0661728204558791
    facing_deg: 156.13633372469693
    height: null
    tilt_deg: 3.2357175199412413
- id: o4
  type: tea-box
  at:
  - 0.43396827389081233
  - -0.39836646197775466
  yaw_deg: -7.383933505317
  pictogram: null
- id: o5
  type: spoon
  at:
  - 0.6067700676225692
  - -0.4485509290521205
  yaw_deg: 17.1924745556368
  pictogram:
    task: pick
    size: 0.05444175799784913
    facing_deg: 196.3425209288452
    height: null
    tilt_deg: 4.062790881108853
- id: o6
  type: tea-box
  at:
  - 0.43836443055822294
  - 0.008269021274278998
  yaw_deg: -25.98367094605984
  pictogram: null
