table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 7.889521468360982
  - 11.395975454299197
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 160
      - 159
      - 116
      accent:
      - 58
      - 124
      - 223
      text: null
      seed: 5235566481724633458
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.46121168234595544
  diffuse: 0.4161097251519512
  direction:
  - -0.6861145761456368
  - 0.5031928218232018
  - -1.0
  gain: 0.6795102132118425
objects:
- id: o0
  type: apple
  at:
  - 0.5223933696346403
  - 0.09994143639319751
  yaw_deg: 25.418649403910514
  pictogram: null
- id: o1
  type: book
  at:
  - 0.54082188880289
  - -0.1932589596867061
  yaw_deg: -15.358876647026584
  pictogram:
    task: hand-over
    size: 0.042885600939756116
    facing_deg: 210.38590097196038
    height: null
    tilt_deg: 13.567941514124593
- id: o2
  type: hairbrush
  at:
  - 0.7476441674589925
  - 0.2621840293456388
  yaw_deg: 16.386428763528173
  pictogram:
    task: brush
    size: 0.06818968229870581
    facing_deg: 210.37986424172095
    height: null
    tilt_deg: 11.555481672476953
- id: o3
  type: spoon
  at:
  - 0.7156680832321296
  - -0.3147775534048497
  yaw_deg: 15.092761478030837
  pictogram: null
- id: o4
  type: plate
  at:
  - 0.8889195441639711
  - -0.3749778003322127
  yaw_deg: -18.471115337260432
  pictogram:
    task: eat
    size: 0.05707993804193038
    facing_deg: 162.16878951581901
    height: null
    tilt_deg: 8.548385361987956
- id: o5
  type: mug-white
  at:
  - 0.8938805074549667
  - -0.025876911912312298
  yaw_deg: -17.071854481870478
  pictogram:
    task: place
    size: 0.06761182107786204
    facing_deg: 194.98464639553578
    height: null
    tilt_deg: 12.701140144514898
