table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 65
      - 60
      - 198
      accent:
      - 189
      - 219
      - 112
      text: null
      seed: 9953264606401699274
  repeat:
  - 7.366345153482646
  - 10.640276332808266
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 147
      - 187
      - 248
      accent:
      - 194
      - 44
      - 221
      text: null
      seed: 10739251548799503389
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
  ambient: 0.485355899555213
  diffuse: 0.6768803023086539
  direction:
  - 0.17873278564401462
  - -0.5369894785442075
  - -1.0
  gain: 1.1047865358860411
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.74815322572998
  - 0.22686839838530864
  yaw_deg: 20.12996450245857
  pictogram:
    task: brush
    size: 0.040212692426735
    facing_deg: 195.85466540746975
    height: null
    tilt_deg: 2.418531943964979
- id: o1
  type: bottle-juice
  at:
  - 0.4492475746794906
  - 0.35439327510615115
  yaw_deg: -4.842863673502382
  pictogram:
    task: pick
    size: 0.06831555063389316
    facing_deg: 191.0463195422154
    height: null
    tilt_deg: 1.0592449378915214
- id: o2
  type: mug-white
  at:
  - 0.47199003586718724
  - 0.042177643689821756
  yaw_deg: -21.52597480320916
  pictogram:
    task: switch-light
    size: 0.05955398955352323
    facing_deg: 153.3944507991638
    height: null
    tilt_deg: 1.361890102776253
- id: o3
  type: mug-blue
  at:
  - 0.7349515198448139
  - -0.3212537624531393
  yaw_deg: 19.93299953647947
  pictogram: null
