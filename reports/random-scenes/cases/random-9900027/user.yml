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
  - 9.318883218430818
  - 13.46060909328896
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 150
      - 98
      - 96
      accent:
      - 132
      - 39
      - 217
      text: null
      seed: 15296724691745342371
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 137
      - 185
      - 202
      accent:
      - 176
      - 203
      - 199
      text: null
      seed: 15897293822146241122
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
  ambient: 0.6321755531287285
  diffuse: 0.3266533125985804
  direction:
  - -0.7947632764456302
  - -0.7298497385745002
  - -1.0
  gain: 1.242684005943769
objects:
- id: o0
  type: spoon
  at:
  - 0.5268185145016474
  - 0.03291333974655171
  yaw_deg: 4.411239864712556
  pictogram:
    task: place
    size: 0.05076312583441987
    facing_deg: 186.29832152902964
    height: null
    tilt_deg: 4.827875023187702
- id: o1
  type: tea-box
  at:
  - 0.6178485799770173
  - 0.2807907366256039
  yaw_deg: 7.145292656126088
  pictogram:
    task: place
    size: 0.04044289670129241
    facing_deg: 196.4786409542924
    height: null
    tilt_deg: 18.46931114777435
- id: o2
  type: book
  at:
  - 0.7880091279202912
  - -0.32794084793277656
  yaw_deg: 18.074351356069222
  pictogram:
    task: pick
    size: 0.04706637161879282
    facing_deg: 151.32248430120586
    height: null
    tilt_deg: 5.374098200256254
