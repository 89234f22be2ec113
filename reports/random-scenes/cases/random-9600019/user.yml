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
      - 165
      - 226
      - 84
      accent:
      - 72
      - 37
      - 96
      text: null
      seed: 11974112519114084523
  repeat:
  - 2.136604385172511
  - 3.086206334138071
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 196
      - 248
      - 222
      accent:
      - 85
      - 144
      - 126
      text: null
      seed: 6403898875075059073
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 110
      - 137
      - 224
      accent:
      - 157
      - 245
      - 220
      text: null
      seed: 3991617852126786440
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
  ambient: 0.6616809503028497
  diffuse: 0.7205577497500749
  direction:
  - 0.15068493691456197
  - -0.5072114270395296
  - -1.0
  gain: 1.0338774071494043
objects:
- id: o0
  type: bottle-water
  at:
  - 0.3951637977754229
  - -0.4326468419138578
  yaw_deg: 10.682823276230543
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.7253787509160226
  - 0.15609268103405605
  yaw_deg: -6.048136748373572
  pictogram:
    task: place
    size: 0.06811385066716728
    facing_deg: 202.91743795275082
    height: null
    tilt_deg: 7.960319292024662
- id: o2
  type: cup-red
  at:
  - 0.7489254587354937
  - -0.2945130224539018
  yaw_deg: 21.715529598259195
  pictogram: null
