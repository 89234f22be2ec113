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
      - 190
      - 201
      - 108
      accent:
      - 217
      - 232
      - 102
      text: null
      seed: 547590711983342815
  repeat:
  - 8.721204421428922
  - 12.597295275397332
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
      kind: speckle
      base:
      - 29
      - 238
      - 164
      accent:
      - 129
      - 155
      - 247
      text: null
      seed: 10535978806764525566
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.38493787654270467
  diffuse: 0.5150499410823468
  direction:
  - -0.2268347561702847
  - 0.2958647302578381
  - -1.0
  gain: 0.8879468596755516
objects:
- id: o0
  type: apple
  at:
  - 0.5521933008742063
  - -0.31861951561272156
  yaw_deg: 16.704643937025885
  pictogram:
    task: switch-light
    size: 0.04485031749117559
    facing_deg: 171.4401993722464
    height: null
    tilt_deg: 6.891014183295905
- id: o1
  type: bottle-juice
  at:
  - 0.7278417834420812
  - -0.036523417976589555
  yaw_deg: -22.315843317352112
  pictogram:
    task: place
    size: 0.05636112431925524
    facing_deg: 183.0924881321103
    height: null
    tilt_deg: 9.252779953696283
- id: o2
  type: hairbrush
  at:
  - 0.8515010311093453
  - -0.27115435418506734
  yaw_deg: -18.98265232076538
  pictogram:
    task: stop
    size: 0.06939947824070496
    facing_deg: 162.390079605914
    height: null
    tilt_deg: 13.355791821665415
- id: o3
  type: tea-box
  at:
  - 0.35889740512342344
  - -0.41637917465045143
  yaw_deg: 15.18103248856741
  pictogram:
    task: brush
    size: 0.06255130314455208
    facing_deg: 186.5671265901357
    height: null
    tilt_deg: 4.747920413877065
- id: o4
  type: mug-white
  at:
  - 0.352643096677571
  - 0.06763375707396993
  yaw_deg: -4.190789021426653
  pictogram:
    task: place
    size: 0.049382330534285854
    facing_deg: 146.6909812127647
    height: null
    tilt_deg: 7.68183022185144
