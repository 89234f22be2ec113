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
      - 96
      - 181
      - 189
      accent:
      - 158
      - 73
      - 219
      text: null
      seed: 17146409585604490656
  repeat:
  - 4.049376640438409
  - 5.849099591744368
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
      kind: stripes
      base:
      - 140
      - 101
      - 109
      accent:
      - 121
      - 133
      - 186
      text: null
      seed: 467023423978794882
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
  ambient: 0.4065014597400793
  diffuse: 0.5951011048536244
  direction:
  - 0.06582955354254272
  - 0.04166068298933856
  - -1.0
  gain: 1.1556596011178486
objects:
- id: o0
  type: spoon
  at:
  - 0.47934188665233074
  - 0.3495428865907048
  yaw_deg: -20.877729418034544
  pictogram:
    task: pick
    size: 0.059977657485878036
    facing_deg: 178.61392949403998
    height: null
    tilt_deg: 13.720392300070685
- id: o1
  type: lamp
  at:
  - 0.6999206723147731
  - -0.02766914952338846
  yaw_deg: -5.5313904101035085
  pictogram:
    task: switch-light
    size: 0.04001778866841327
    facing_deg: 145.15352634934564
    height: null
    tilt_deg: 17.76430198097855
- id: o2
  type: bottle-water
  at:
  - 0.9159764534193217
  - -0.19923873413851811
  yaw_deg: 12.80846992794364
  pictogram:
    task: pick
    size: 0.042827972452754395
    facing_deg: 158.66426237256786
    height: null
    tilt_deg: 19.61551338513977
- id: o3
  type: mug-blue
  at:
  - 0.7560366227847385
  - 0.14579121519089622
  yaw_deg: -12.608546595225665
  pictogram:
    task: pick
    size: 0.06274044461348224
    facing_deg: 177.6945509227108
    height: null
    tilt_deg: 8.871994625424854
- id: o4
  type: apple
  at:
  - 0.6359987195219575
  - -0.3485974018693041
  yaw_deg: 8.952154867701559
  pictogram: null
- id: o5
  type: plate
  at:
  - 0.6748658512949314
  - 0.30201448442752143
  yaw_deg: -17.37494259019478
  pictogram:
    task: eat
    size: 0.0506969782492763
    facing_deg: 169.40303658979963
    height: null
    tilt_deg: 17.994074580528267
- id: o6
  type: book
  at:
  - 0.48756610717753845
  - 0.18758643273950826
  yaw_deg: 3.6152555099003933
  pictogram:
    task: place
    size: 0.060670615716872
    facing_deg: 200.003813416143
    height: null
    tilt_deg: 8.942233299768159
- id: o7
  type: tea-box
  at:
  - 0.5083671535306008
  - -0.23407540593365062
  yaw_deg: 15.036828606291365
  pictogram:
    task: hand-over
    size: 0.06621362309947813
    facing_deg: 189.30520264725513
    height: null
    tilt_deg: 16.741944240171005
