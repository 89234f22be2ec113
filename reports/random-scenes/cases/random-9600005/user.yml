table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 8.64867215372839
  - 12.492526444274342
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
      kind: wood
      base:
      - 174
      - 72
      - 55
      accent:
      - 83
      - 48
      - 23
      text: null
      seed: 18244158061973490995
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.475412251627223
  diffuse: 0.5216305131507661
  direction:
  - 0.6504776874965732
  - 0.6258817487189074
  - -1.0
  gain: 0.7683411462610922
objects:
- id: o0
  type: tea-box
  at:
  - 0.6474814652653994
  - 0.008939173289132808
  yaw_deg: -21.64201516261427
  pictogram:
    task: pick
    size: 0.051245393290522766
    facing_deg: 186.54870625183054
    height: null
    tilt_deg: 18.38254162915424
- id: o1
  type: plate
  at:
  - 0.39398356827630315
  - 0.1470421492524241
  yaw_deg: 5.8581754416678535
  pictogram:
    task: pick
    size: 0.05706539902650946
    facing_deg: 207.00302308452083
    height: null
    tilt_deg: 5.5749939555289085
- id: o2
  type: apple
  at:
  - 0.3750901696390261
  - -0.03193920652954079
  yaw_deg: -21.5715014487643
  pictogram: null
- id: o3
  type: plate
  at:
  - 0.6512706969360278
  - 0.36077755041488296
  yaw_deg: -27.355622119141273
  pictogram:
    task: eat
    size: 0.05244077806964751
    facing_deg: 208.55014631139886
    height: null
    tilt_deg: 14.221845787520436
- id: o4
  type: fork
  at:
  - 0.39440732485303953
  - -0.2696251685597072
  yaw_deg: -22.30442985424258
  pictogram: null
- id: o5
  type: book
  at:
  - 0.6027757640902179
  - -0.1889456339127806
  yaw_deg: 12.722940251668497
  pictogram:
    task: place
    size: 0.04826158768207947
    facing_deg: 146.6716325584921
    height: null
    tilt_deg: 14.104571859792646
