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
      - 21
      - 124
      - 193
      accent:
      - 203
      - 140
      - 243
      text: null
      seed: 11104432672023908538
  repeat:
  - 5.8414875269918145
  - 8.437704205654843
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 187
      - 74
      - 203
      accent:
      - 249
      - 81
      - 149
      text: null
      seed: 9519881057284217444
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 104
      - 69
      - 125
      accent:
      - 76
      - 203
      - 210
      text: null
      seed: 11487992008139928460
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5674581248805349
  diffuse: 0.5792860582959231
  direction:
  - 0.7214623911771156
  - -0.04131874994994433
  - -1.0
  gain: 0.6144535789769294
objects:
- id: o0
  type: cup-red
  at:
  - 0.755278800418333
  - -0.3216423478003287
  yaw_deg: 14.861780054620922
  pictogram:
    task: place
    size: 0.046889401587705805
    facing_deg: 170.11755378088338
    height: null
    tilt_deg: 14.515846447138694
- id: o1
  type: spoon
  at:
  - 0.6747784225979977
  - 0.17846667863127427
  yaw_deg: 1.0246864730413137
  pictogram:
    task: place
    size: 0.053547549775464165
    facing_deg: 147.0499366152419
    height: null
    tilt_deg: 3.415526741253543
- id: o2
  type: tea-box
  at:
  - 0.46608654895058793
  - 0.10548750031838879
  yaw_deg: 4.366335148817001
  pictogram:
    task: place
    size: 0.047150868643398
    facing_deg: 176.43593196038788
    height: null
    tilt_deg: 10.559808725151342
- id: o3
  type: apple
  at:
  - 0.500950861346445
  - -0.07321302181309229
  yaw_deg: 13.543695179563855
  pictogram: null
