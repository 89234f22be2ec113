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
      - 213
      - 172
      - 157
      accent:
      - 200
      - 178
      - 170
      text: null
      seed: 18354072018126987854
  repeat:
  - 6.093883824829641
  - 8.802276635865036
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 173
      - 117
      - 152
      accent:
      - 237
      - 134
      - 108
      text: null
      seed: 9769780367933448970
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 106
      - 222
      - 47
      accent:
      - 231
      - 235
      - 213
      text: null
      seed: 4995980880591630646
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.36561138858463416
  diffuse: 0.7051350117829016
  direction:
  - -0.24204984024375276
  - 0.010353068025385825
  - -1.0
  gain: 0.8959837866124681
objects:
- id: o0
  type: apple
  at:
  - 0.88988298297907
  - 0.06584660439232204
  yaw_deg: 22.199898586978996
  pictogram: null
- id: o1
  type: plate
  at:
  - 0.4128825445209984
  - -0.42831566207096144
  yaw_deg: 16.149967188464814
  pictogram:
    task: eat
    size: 0.04076007017720759
    facing_deg: 207.32541697154855
    height: null
    tilt_deg: 6.219255365232339
- id: o2
  type: mug-blue
  at:
  - 0.7524933187501308
  - -0.40882906888945236
  yaw_deg: -14.358643675928908
  pictogram:
    task: place
    size: 0.04265473462970861
    facing_deg: 200.35937117801632
    height: null
    tilt_deg: 1.4123404908957404
