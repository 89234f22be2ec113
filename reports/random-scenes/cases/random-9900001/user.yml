table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 2.2858741529597797
  - 3.301818220941904
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 146
      - 76
      - 58
      accent:
      - 237
      - 219
      - 214
      text: null
      seed: 7690389816670934080
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 248
      - 210
      - 128
      accent:
      - 220
      - 216
      - 200
      text: null
      seed: 18257031001676067679
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6384836673606067
  diffuse: 0.4920747852859754
  direction:
  - -0.11613487439391545
  - -0.2275139465306314
  - -1.0
  gain: 0.7993952905471015
objects:
- id: o0
  type: bottle-water
  at:
  - 0.43081896949703524
  - -0.4351620491154499
  yaw_deg: 1.0760233165857578
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.4356742942241195
  - 0.2022445456036647
  yaw_deg: 22.257777269628654
  pictogram:
    task: hand-over
    size: 0.04787152098210087
    facing_deg: 181.14644180036868
    height: null
    tilt_deg: 4.167071987102999
- id: o2
  type: book
  at:
  - 0.9151084351991521
  - 0.3654547083291586
  yaw_deg: -29.225947468683163
  pictogram:
    task: hand-over
    size: 0.0633285827909435
    facing_deg: 154.140881439635
    height: null
    tilt_deg: 6.907448843198747
- id: o3
  type: mug-blue
  at:
  - 0.8373915688040138
  - -0.21074819561531477
  yaw_deg: -25.64342565156243
  pictogram: null
