table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 104
      - 134
      - 115
      accent:
      - 146
      - 22
      - 35
      text: null
      seed: 8054909583777418025
  repeat:
  - 8.476674282157628
  - 12.244085074227684
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 136
      - 155
      - 247
      accent:
      - 117
      - 194
      - 234
      text: null
      seed: 16698712183878439395
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.474597943854104
  diffuse: 0.8610993432719367
  direction:
  - -0.6327356591012538
  - -0.28946231491218133
  - -1.0
  gain: 0.733091085127156
objects:
- id: o0
  type: book
  at:
  - 0.8585911436261079
  - 0.1643266338398701
  yaw_deg: -10.575528311818733
  pictogram:
    task: pick
    size: 0.04969256096300979
    facing_deg: 188.23617106022775
    height: null
    tilt_deg: 4.895385261697971
- id: o1
  type: hairbrush
  at:
  - 0.7651677875166265
  - -0.4093161201560427
  yaw_deg: -11.531913703779466
  pictogram:
    task: place
    size: 0.05247078066714569
    facing_deg: 189.38203597938852
    height: null
    tilt_deg: 8.42760820142158
- id: o2
  type: mug-blue
  at:
  - 0.7665125811267247
  - -0.029585079562835404
  yaw_deg: -3.0543697225136412
  pictogram:
    task: hand-over
    size: 0.06155547188618815
    facing_deg: 178.36700809905776
    height: null
    tilt_deg: 19.169712179443916
