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
      - 87
      - 158
      - 246
      accent:
      - 193
      - 204
      - 219
      text: null
      seed: 7387541749283470102
  repeat:
  - 8.771744716120473
  - 12.670297923285128
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 137
      - 127
      - 20
      accent:
      - 36
      - 218
      - 40
      text: null
      seed: 17103346510425192265
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5696245825949814
  diffuse: 0.39134441663291464
  direction:
  - -0.46759893513938666
  - -0.3087788519208534
  - -1.0
  gain: 1.2843657315293384
objects:
- id: o0
  type: bottle-water
  at:
  - 0.6829091106982533
  - 0.37318981749197616
  yaw_deg: -19.928145706088518
  pictogram:
    task: pick
    size: 0.048218691688187126
    facing_deg: 172.29123922521714
    height: null
    tilt_deg: 11.795602033009569
- id: o1
  type: apple
  at:
  - 0.8098419940357545
  - -0.17289307833393625
  yaw_deg: -26.728809382102302
  pictogram: null
- id: o2
  type: apple
  at:
  - 0.44256569369343557
  - -0.42709287738988855
  yaw_deg: 16.857891224914177
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.35216894095931495
  - 0.06378590259322107
  yaw_deg: 8.316857367075379
  pictogram: null
- id: o4
  type: book
  at:
  - 0.7324165985770834
  - -0.45323884880927523
  yaw_deg: 13.255009693294674
  pictogram:
    task: pick
    size: 0.0548523432674367
    facing_deg: 207.26709179010982
    height: null
    tilt_deg: 13.605922652529996
