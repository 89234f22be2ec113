table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 77
      - 130
      - 145
      accent:
      - 104
      - 64
      - 118
      text: null
      seed: 5502477896828878597
  repeat:
  - 7.715385618121921
  - 11.144445892842775
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 146
      - 74
      - 181
      accent:
      - 136
      - 120
      - 245
      text: null
      seed: 3176906728998501127
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 193
      - 98
      - 20
      accent:
      - 211
      - 195
      - 179
      text: null
      seed: 6204233008783718054
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.517089447926517
  diffuse: 0.5431240108288851
  direction:
  - 0.7784974400628781
  - -0.3300956234619811
  - -1.0
  gain: 0.7321945675420425
objects:
- id: o0
  type: apple
  at:
  - 0.8997920988537593
  - -0.43830905023996714
  yaw_deg: 8.884757114656871
  pictogram: null
- id: o1
  type: fork
  at:
  - 0.6051390739425073
  - -0.3356296693659212
  yaw_deg: -29.372454763941693
  pictogram:
    task: pick
    size: 0.060923511207536765
    facing_deg: 201.27095755417218
    height: null
    tilt_deg: 3.8010524190392614
- id: o2
  type: spoon
  at:
  - 0.8609217613293201
  - 0.1531448321834665
  yaw_deg: -21.775468668442596
  pictogram:
    task: place
    size: 0.04463393261232538
    facing_deg: 160.52982363396308
    height: null
    tilt_deg: 4.126331123633076
- id: o3
  type: mug-blue
  at:
  - 0.4989224992712621
  - -0.062712833225596
  yaw_deg: 18.176283429002865
  pictogram:
    task: pick
    size: 0.04482146527930992
    facing_deg: 203.274739133859
    height: null
    tilt_deg: 9.158740690782583
- id: o4
  type: hairbrush
  at:
  - 0.5300606701225571
  - 0.3922300082200305
  yaw_deg: -3.427722880073908
  pictogram:
    task: brush
    size: 0.05934807671580941
    facing_deg: 182.74063568712268
    height: null
    tilt_deg: 18.447832397968938
