table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 73
      - 192
      - 152
      accent:
      - 125
      - 142
      - 157
      text: null
      seed: 13995954314049018616
  repeat:
  - 9.39896235476581
  - 13.57627895688395
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 101
      - 230
      - 54
      accent:
      - 89
      - 80
      - 78
      text: null
      seed: 3582166848013726873
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5680333958233845
  diffuse: 0.6636204923434821
  direction:
  - -0.1982223967283293
  - 0.160852419422989
  - -1.0
  gain: 1.0564644917603068
objects:
- id: o0
  type: plate
  at:
  - 0.6473520126109397
  - 0.23204322392114918
  yaw_deg: 25.898667717073458
  pictogram:
    task: place
    size: 0.0407517162156383
    facing_deg: 204.89633361787946
    height: null
    tilt_deg: 5.318905170519699
- id: o1
  type: bottle-juice
  at:
  - 0.6363999137490697
  - -0.36643580733229625
  yaw_deg: -17.85106458667991
  pictogram:
    task: place
    size: 0.06723759472699702
    facing_deg: 154.20325354109673
    height: null
    tilt_deg: 5.73471878784535
- id: o2
  type: plate
  at:
  - 0.8786304063489745
  - 0.38041202324801837
  yaw_deg: 24.050040193903484
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.3293604414402901
  - -0.0027972121485880133
  yaw_deg: 18.729606430912057
  pictogram:
    task: pick
    size: 0.047966255244561246
    facing_deg: 147.634704005049
    height: null
    tilt_deg: 9.506555780187043
- id: o4
  type: apple
  at:
  - 0.8304244393328472
  - -0.032603636217452346
  yaw_deg: 8.625580078768088
  pictogram: null
