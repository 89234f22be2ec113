table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 6.118541584421633
  - 8.837893399720137
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 133
      - 88
      - 176
      accent:
      - 66
      - 124
      - 235
      text: null
      seed: 9578901190895155414
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.597825836716848
  diffuse: 0.6741450513764227
  direction:
  - 0.45987643682419876
  - 0.7601829654230141
  - -1.0
  gain: 0.6253669682044216
objects:
- id: o0
  type: mug-blue
  at:
  - 0.8948287932190979
  - -0.3415412134211177
  yaw_deg: 25.357165200461466
  pictogram:
    task: pick
    size: 0.04112187744452672
    facing_deg: 204.52963031572142
    height: null
    tilt_deg: 17.0780136094209
- id: o1
  type: apple
  at:
  - 0.8902693967831932
  - 0.2558734355764212
  yaw_deg: -20.60205321376852
  pictogram: null
- id: o2
  type: fork
  at:
  - 0.5303533034536909
  - 0.135168982951659
  yaw_deg: -25.362471678065532
  pictogram: null
- id: o3
  type: cup-red
  at:
  - 0.4450084411978925
  - 0.3897970389569862
  yaw_deg: 28.003986352226747
  pictogram: null
- id: o4
  type: spoon
  at:
  - 0.7683969067292697
  - -0.12861863378093083
  yaw_deg: 6.27481312320257
  pictogram: null
- id: o5
  type: apple
  at:
  - 0.47011486296201377
  - -0.35083713232713115
  yaw_deg: -14.858853510843497
  pictogram: null
- id: o6
  type: tea-box
  at:
  - 0.7320227086180927
  - 0.09777036303101667
  yaw_deg: 22.852889887419593
  pictogram:
    task: hand-over
    size: 0.04214616883440255
    facing_deg: 187.51538573385085
    height: null
    tilt_deg: 16.097316079739024
