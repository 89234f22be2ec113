table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 4.100328972712164
  - 5.922697405028682
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 178
      - 199
      - 132
      accent:
      - 48
      - 61
      - 59
      text: null
      seed: 739255657832816096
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
  ambient: 0.5525617325037623
  diffuse: 0.6697766180755811
  direction:
  - -0.3681541549897208
  - 0.6519535769272828
  - -1.0
  gain: 0.7365869761780759
objects:
- id: o0
  type: mug-blue
  at:
  - 0.8146575476847885
  - -0.1635452604888481
  yaw_deg: 23.005188991276206
  pictogram:
    task: drink
    size: 0.045440799208351375
    facing_deg: 198.79118077994656
    height: null
    tilt_deg: 18.133212341843006
- id: o1
  type: book
  at:
  - 0.9065585359205284
  - 0.07121940718598774
  yaw_deg: 17.027708572015484
  pictogram:
    task: stop
    size: 0.04119147421942328
    facing_deg: 178.0475172087105
    height: null
    tilt_deg: 5.130127494906573
- id: o2
  type: mug-white
  at:
  - 0.5464954621184855
  - -0.28517520296786353
  yaw_deg: -25.73255149078712
  pictogram:
    task: hand-over
    size: 0.06009830857266098
    facing_deg: 152.68277984864136
    height: null
    tilt_deg: 12.203813260586603
- id: o3
  type: mug-white
  at:
  - 0.38660433880059314
  - -0.2481973869845339
  yaw_deg: -11.76714739485454
  pictogram:
    task: brush
    size: 0.06201242423082172
    facing_deg: 185.1047492790958
    height: null
    tilt_deg: 3.5776353506306346
