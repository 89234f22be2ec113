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
      - 154
      - 68
      - 189
      accent:
      - 162
      - 128
      - 229
      text: null
      seed: 12803652748584959834
  repeat:
  - 7.907792972876997
  - 11.422367627488995
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 52
      - 78
      - 149
      accent:
      - 63
      - 206
      - 93
      text: null
      seed: 4355285470968178028
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 180
      - 149
      - 149
      accent:
      - 77
      - 157
      - 110
      text: null
      seed: 3556208401729059858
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
  ambient: 0.4808039959741098
  diffuse: 0.8669362128571234
  direction:
  - 0.7454290012250422
  - 0.6236402150190341
  - -1.0
  gain: 1.2531495010986222
objects:
- id: o0
  type: mug-white
  at:
  - 0.9138345508731756
  - -0.21302314768617944
  yaw_deg: 17.41974975810843
  pictogram:
    task: pick
    size: 0.0431516491453937
    facing_deg: 185.56142228564667
    height: null
    tilt_deg: 0.39746630288559626
- id: o1
  type: mug-blue
  at:
  - 0.6858317649064772
  - 0.36051933483173343
  yaw_deg: -17.64380211188227
  pictogram:
    task: pick
    size: 0.05340192231098184
    facing_deg: 155.65816422008825
    height: null
    tilt_deg: 18.48627727887701
- id: o2
  type: book
  at:
  - 0.7005218650946887
  - 0.04489765005633988
  yaw_deg: 2.773379427788022
  pictogram:
    task: scratch
    size: 0.05160725511285965
    facing_deg: 214.55415795871812
    height: null
    tilt_deg: 18.983013819469168
- id: o3
  type: book
  at:
  - 0.8441728491571894
  - 0.15430410415083362
  yaw_deg: -9.385707281900928
  pictogram:
    task: pick
    size: 0.05993973618169755
    facing_deg: 190.85476117019152
    height: null
    tilt_deg: 19.219899337743264
