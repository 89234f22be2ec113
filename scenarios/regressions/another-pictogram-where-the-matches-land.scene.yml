# The table of seed 3000012 (scene::random_case), as generated.
table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:board.jpg
      crop: null
  repeat:
  - 2.4939287839200937
  - 3.6023415767734686
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 215
      - 31
      - 65
      accent:
      - 178
      - 223
      - 244
      text: null
      seed: 6769762405384185790
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 41
      - 246
      - 31
      accent:
      - 69
      - 109
      - 59
      text: null
      seed: 14073571883511110096
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:board.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.45921237114219765
  diffuse: 0.6638795405245752
  direction:
  - 0.26486781232865364
  - -0.010211391195085517
  - -1.0
  gain: 1.532959318836419
objects:
- id: o0
  type: mug-blue
  at:
  - 0.5265357268927511
  - 0.10137423139901368
  yaw_deg: 12.069745668580168
  pictogram:
    task: hand-over
    size: 0.06806891855326647
    facing_deg: 189.54688872390713
    height: null
    tilt_deg: 7.772753523368143
- id: o1
  type: tea-box
  at:
  - 0.34483125733366243
  - -0.05818580030322021
  yaw_deg: 25.934625543578903
  pictogram:
    task: place
    size: 0.049399593726784145
    facing_deg: 176.7677682316673
    height: null
    tilt_deg: 11.359531385384841
- id: o2
  type: apple
  at:
  - 0.646231922307754
  - -0.1782077104626162
  yaw_deg: 16.465818160864423
  pictogram: null
