table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 7.412230296978429
  - 10.706554873413285
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 145
      - 123
      - 20
      accent:
      - 39
      - 83
      - 38
      text: null
      seed: 6812001889166616907
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 167
      - 118
      - 200
      accent:
      - 108
      - 192
      - 159
      text: null
      seed: 458819081361802125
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
  ambient: 0.37240077039009695
  diffuse: 0.36514198077347676
  direction:
  - 0.1589934936008366
  - -0.14913945141349283
  - -1.0
  gain: 0.7864097189745743
objects:
- id: o0
  type: spoon
  at:
  - 0.4257071721085347
  - -0.1000468164785871
  yaw_deg: 6.2814213251455655
  pictogram:
    task: pick
    size: 0.04636390654395067
    facing_deg: 190.9668013735207
    height: null
    tilt_deg: 5.611334112812818
- id: o1
  type: bottle-juice
  at:
  - 0.43705952501733847
  - -0.30235663520169626
  yaw_deg: 25.458993588562954
  pictogram:
    task: fill-cup
    size: 0.06016451276215082
    facing_deg: 207.27506139561433
    height: null
    tilt_deg: 3.1458289259690897
- id: o2
  type: tea-box
  at:
  - 0.34640070785610866
  - 0.17075418589870656
  yaw_deg: 14.214791831418935
  pictogram: null
- id: o3
  type: cup-red
  at:
  - 0.8947161809327913
  - 0.20398898049350722
  yaw_deg: -20.167672456100934
  pictogram:
    task: fill-cup
    size: 0.054121732538463786
    facing_deg: 159.85700399414335
    height: null
    tilt_deg: 5.770022945793163
- id: o4
  type: cup-red
  at:
  - 0.9043248053007201
  - -0.2824014622762126
  yaw_deg: 4.843186686271274
  pictogram: null
- id: o5
  type: spoon
  at:
  - 0.8284719765511167
  - 0.021249934194287425
  yaw_deg: 20.42928023143365
  pictogram: null
- id: o6
  type: spoon
  at:
  - 0.5250550969155345
  - 0.2509041964569967
  yaw_deg: -14.517282917746783
  pictogram:
    task: fill-cup
    size: 0.04523251126141773
    facing_deg: 199.41453701811216
    height: null
    tilt_deg: 7.637461497211295
