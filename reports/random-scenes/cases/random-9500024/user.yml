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
      - 32
      - 115
      - 195
      accent:
      - 191
      - 90
      - 42
      text: null
      seed: 14584147628683043616
  repeat:
  - 6.9712161120025815
  - 10.06953438400373
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 133
      - 79
      - 113
      accent:
      - 188
      - 177
      - 149
      text: null
      seed: 1723659794701081013
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5412675469133813
  diffuse: 0.39619731496051125
  direction:
  - 0.11673931533387427
  - 0.661820501967868
  - -1.0
  gain: 0.9938703084887399
objects:
- id: o0
  type: tea-box
  at:
  - 0.7822662877532732
  - 0.22996114403899012
  yaw_deg: -8.33018090127279
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.3338606555512186
  - 0.2631268208554074
  yaw_deg: -0.19086409056248144
  pictogram:
    task: place
    size: 0.040735835706368594
    facing_deg: 149.4599195812404
    height: null
    tilt_deg: 1.1752653852790784
- id: o2
  type: book
  at:
  - 0.6431344578274002
  - 0.41382739300984606
  yaw_deg: 8.85449148079767
  pictogram:
    task: place
    size: 0.06757363297695629
    facing_deg: 209.94047669304547
    height: null
    tilt_deg: 6.4139666223617375
- id: o3
  type: tea-box
  at:
  - 0.747101889281524
  - -0.38836122315535726
  yaw_deg: 11.733604237506825
  pictogram: null
- id: o4
  type: plate
  at:
  - 0.6264780338031397
  - -0.1424387066590349
  yaw_deg: -11.374117575711566
  pictogram: null
