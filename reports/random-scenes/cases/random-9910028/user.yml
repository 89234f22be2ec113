table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 118
      - 91
      - 115
      accent:
      - 97
      - 157
      - 30
      text: null
      seed: 16090974127852912896
  repeat:
  - 5.655912314313923
  - 8.169651120675667
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 224
      - 170
      - 98
      accent:
      - 144
      - 78
      - 109
      text: null
      seed: 10928818564042096674
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 37
      - 184
      - 195
      accent:
      - 48
      - 232
      - 130
      text: null
      seed: 11180222208351771603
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
  ambient: 0.7133558784040228
  diffuse: 0.6488043139393861
  direction:
  - 0.5349428981673587
  - -0.0021068246430810955
  - -1.0
  gain: 1.5722556984844163
objects:
- id: o0
  type: book
  at:
  - 0.6166273575007767
  - -0.3592636661153169
  yaw_deg: -7.81321331778971
  pictogram:
    task: pick
    size: 0.057099552229637744
    facing_deg: 172.7442651209198
    height: null
    tilt_deg: 14.877131670090993
- id: o1
  type: mug-blue
  at:
  - 0.6560167677694514
  - -0.14188899917619577
  yaw_deg: 10.857990077850317
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.3775536633554688
  - -0.4263786940588672
  yaw_deg: -3.8275852658279987
  pictogram:
    task: pick
    size: 0.06913893088217384
    facing_deg: 173.04953996246294
    height: null
    tilt_deg: 9.251049112864514
