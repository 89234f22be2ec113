table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 5.534790504331834
  - 7.994697395145983
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 34
      - 59
      - 138
      accent:
      - 133
      - 85
      - 176
      text: null
      seed: 5651576676919689697
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 237
      - 102
      - 209
      accent:
      - 48
      - 136
      - 206
      text: null
      seed: 13240792142198938222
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
  ambient: 0.3954824906976256
  diffuse: 0.38741357438015356
  direction:
  - -0.03959364520771125
  - -0.6627569187292089
  - -1.0
  gain: 0.833211394384744
objects:
- id: o0
  type: cup-red
  at:
  - 0.8477068014805832
  - -0.3462369764584464
  yaw_deg: 0.08191408192215022
  pictogram:
    task: drink
    size: 0.0417517486986041
    facing_deg: 171.88345535810237
    height: null
    tilt_deg: 5.764745644688327
- id: o1
  type: mug-blue
  at:
  - 0.5020823522516559
  - -0.18672147749677392
  yaw_deg: -13.513463914311991
  pictogram: null
- id: o2
  type: cup-red
  at:
  - 0.641307658713548
  - 0.18278085713517928
  yaw_deg: 3.3543597723961867
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.4253254259895497
  - 0.42226720456851563
  yaw_deg: 17.78210556658871
  pictogram: null
- id: o4
  type: apple
  at:
  - 0.6689233664020768
  - -0.44540441462325253
  yaw_deg: -20.58076474448571
  pictogram: null
- id: o5
  type: book
  at:
  - 0.7986645376089345
  - 0.3050540573443084
  yaw_deg: -18.382990008102777
  pictogram:
    task: place
    size: 0.04064058672452159
    facing_deg: 169.22201756827965
    height: null
    tilt_deg: 4.385691921898749
- id: o6
  type: cup-red
  at:
  - 0.34323224490489956
  - -0.45597851756573293
  yaw_deg: -6.472368515020385
  pictogram: null
