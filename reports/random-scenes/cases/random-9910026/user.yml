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
      - 45
      - 104
      - 84
      accent:
      - 22
      - 180
      - 44
      text: null
      seed: 7173286795301672636
  repeat:
  - 4.632641691414188
  - 6.691593554264937
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 91
      - 158
      - 91
      accent:
      - 141
      - 148
      - 159
      text: null
      seed: 11349870524444770260
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 54
      - 144
      - 173
      accent:
      - 241
      - 82
      - 237
      text: null
      seed: 8733747967011696794
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4259561127941737
  diffuse: 0.7650050523314248
  direction:
  - -0.18818975340533017
  - -0.7912688864466756
  - -1.0
  gain: 0.7576774817655519
objects:
- id: o0
  type: lamp
  at:
  - 0.40858549807820066
  - 0.2038802428506898
  yaw_deg: 6.704627212977549
  pictogram:
    task: switch-light
    size: 0.05783683371511869
    facing_deg: 176.14091090275616
    height: null
    tilt_deg: 17.369091072980858
- id: o1
  type: fork
  at:
  - 0.6966481383281402
  - 0.44710108523933006
  yaw_deg: 7.817831377486627
  pictogram:
    task: eat
    size: 0.06880697710917842
    facing_deg: 159.87407402826372
    height: null
    tilt_deg: 4.561349315040153
- id: o2
  type: lamp
  at:
  - 0.47843925320472713
  - 0.01496322068544469
  yaw_deg: -7.427021009549648
  pictogram:
    task: switch-light
    size: 0.051589716523895296
    facing_deg: 187.61024289620806
    height: null
    tilt_deg: 17.38844948007282
- id: o3
  type: apple
  at:
  - 0.8162944808834387
  - 0.2547931545388189
  yaw_deg: 10.005387713624657
  pictogram: null
- id: o4
  type: apple
  at:
  - 0.35843013629698733
  - 0.37122021160942964
  yaw_deg: 13.377671052252524
  pictogram: null
