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
      - 189
      - 163
      - 103
      accent:
      - 146
      - 128
      - 71
      text: null
      seed: 10699510084033823368
  repeat:
  - 6.792535854133623
  - 9.811440678193012
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 209
      - 42
      - 146
      accent:
      - 62
      - 205
      - 215
      text: null
      seed: 461302379749623065
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 119
      - 226
      - 224
      accent:
      - 208
      - 126
      - 75
      text: null
      seed: 2662644469545144492
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.47983915218264195
  diffuse: 0.5568350232211949
  direction:
  - 0.005284418533750945
  - -0.34923155121650107
  - -1.0
  gain: 0.5467508239358855
objects:
- id: o0
  type: mug-white
  at:
  - 0.5464411852993569
  - -0.14015208612070915
  yaw_deg: 1.3196593568719095
  pictogram:
    task: hand-over
    size: 0.06863878195287457
    facing_deg: 151.84541406491803
    height: null
    tilt_deg: 10.527019926209583
- id: o1
  type: mug-white
  at:
  - 0.4600321777382509
  - 0.22690536111499188
  yaw_deg: 15.90596228905644
  pictogram:
    task: hand-over
    size: 0.06968142298944283
    facing_deg: 208.05665569047352
    height: null
    tilt_deg: 1.639764954885523
- id: o2
  type: mug-white
  at:
  - 0.7060768179684842
  - 0.27396322278852797
  yaw_deg: -9.165701216420953
  pictogram:
    task: drink
    size: 0.044275361148256254
    facing_deg: 160.35802341528432
    height: null
    tilt_deg: 12.738422101440374
- id: o3
  type: bottle-water
  at:
  - 0.8801396127547558
  - 0.28616855217817794
  yaw_deg: -5.746383022338932
  pictogram:
    task: pick
    size: 0.04337318405230542
    facing_deg: 161.74326282028068
    height: null
    tilt_deg: 2.5160596205722596
- id: o4
  type: spoon
  at:
  - 0.8279267979221112
  - 0.07052247089732928
  yaw_deg: 26.053936006145925
  pictogram:
    task: eat
    size: 0.05406297968193953
    facing_deg: 164.30894564101766
    height: null
    tilt_deg: 8.199864584416572
