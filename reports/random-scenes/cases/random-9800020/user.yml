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
      - 229
      - 42
      - 47
      accent:
      - 73
      - 126
      - 176
      text: null
      seed: 14685248830381181231
  repeat:
  - 6.826932685807565
  - 9.861124990610927
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 131
      - 58
      - 202
      accent:
      - 94
      - 243
      - 65
      text: null
      seed: 7602455379080673169
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 25
      - 249
      - 144
      accent:
      - 52
      - 24
      - 75
      text: null
      seed: 12974960304587475121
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
  ambient: 0.5599874340108331
  diffuse: 0.5461271823980305
  direction:
  - 0.20815770223593733
  - 0.07876061869026818
  - -1.0
  gain: 1.241463179537015
objects:
- id: o0
  type: book
  at:
  - 0.8459225681538692
  - 0.34071176590636604
  yaw_deg: -1.4772759457732363
  pictogram:
    task: pick
    size: 0.06650168089120422
    facing_deg: 189.99934763088828
    height: null
    tilt_deg: 11.867344747228014
- id: o1
  type: mug-blue
  at:
  - 0.6710874914511807
  - -0.4554609201190637
  yaw_deg: 28.71661231039289
  pictogram:
    task: pick
    size: 0.06619259233109935
    facing_deg: 160.63701656087477
    height: null
    tilt_deg: 10.514355702632713
- id: o2
  type: lamp
  at:
  - 0.4419715668209062
  - -0.32220248415407904
  yaw_deg: -14.020184644851344
  pictogram: null
