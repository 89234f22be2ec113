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
  - 4.715354107039175
  - 6.811067043501032
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 94
      - 86
      - 206
      accent:
      - 22
      - 193
      - 244
      text: null
      seed: 12766376364233697807
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 108
      - 240
      - 214
      accent:
      - 147
      - 148
      - 70
      text: null
      seed: 4880965560504655037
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
  ambient: 0.6646331175770603
  diffuse: 0.6175537802927789
  direction:
  - 0.6260748762508772
  - 0.03545485991001418
  - -1.0
  gain: 0.5592588246242775
objects:
- id: o0
  type: plate
  at:
  - 0.32958195922008104
  - -0.02494422844905904
  yaw_deg: -20.752630911088513
  pictogram:
    task: pick
    size: 0.06714042042980503
    facing_deg: 180.88340593581205
    height: null
    tilt_deg: 10.33968049084713
- id: o1
  type: book
  at:
  - 0.7956953625483443
  - -0.31380171561593884
  yaw_deg: -3.786926341389524
  pictogram:
    task: pick
    size: 0.06409980170150886
    facing_deg: 186.39874477369403
    height: null
    tilt_deg: 11.31248276585945
- id: o2
  type: bottle-juice
  at:
  - 0.8427841884192129
  - 0.03331832738253606
  yaw_deg: -11.410636326623496
  pictogram:
    task: pick
    size: 0.06833298535963658
    facing_deg: 169.50378337086642
    height: null
    tilt_deg: 6.868964795108203
