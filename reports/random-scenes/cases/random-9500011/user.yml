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
      - 206
      - 135
      - 58
      accent:
      - 190
      - 91
      - 22
      text: null
      seed: 12963006451033607357
  repeat:
  - 9.158386253799813
  - 13.228780144377508
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 212
      - 170
      - 178
      accent:
      - 136
      - 175
      - 65
      text: null
      seed: 433815454214830869
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 221
      - 227
      - 206
      accent:
      - 69
      - 235
      - 85
      text: null
      seed: 7594716854947371775
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4474704502704638
  diffuse: 0.5042651374051031
  direction:
  - 0.44437720645715695
  - -0.3602980521091983
  - -1.0
  gain: 0.7346983006673339
objects:
- id: o0
  type: apple
  at:
  - 0.6936333179204563
  - 0.060466176124668626
  yaw_deg: 13.549474882031866
  pictogram: null
- id: o1
  type: bottle-water
  at:
  - 0.5054924651233329
  - -0.26035172400116674
  yaw_deg: 11.30253881290799
  pictogram:
    task: pick
    size: 0.04957403771208777
    facing_deg: 171.9922283920527
    height: null
    tilt_deg: 10.905800210978352
- id: o2
  type: fork
  at:
  - 0.8065076577800062
  - -0.1898005958623133
  yaw_deg: 7.763106759132356
  pictogram:
    task: pick
    size: 0.06529887385947837
    facing_deg: 152.25462602864937
    height: null
    tilt_deg: 9.573906285688016
- id: o3
  type: apple
  at:
  - 0.6619217180003321
  - 0.303832212866419
  yaw_deg: -28.96820728925594
  pictogram: null
