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
      - 172
      - 194
      - 133
      accent:
      - 136
      - 65
      - 87
      text: null
      seed: 4930598509657521170
  repeat:
  - 2.0692544567062647
  - 2.9889231041312714
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 146
      - 62
      - 243
      accent:
      - 232
      - 193
      - 202
      text: null
      seed: 1428290109023412445
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3888173961054986
  diffuse: 0.7526829461864449
  direction:
  - -0.4976751904089305
  - -0.5786705014584563
  - -1.0
  gain: 0.7609494270818826
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.4855759213351327
  - -0.44872331863386816
  yaw_deg: 19.83225473961427
  pictogram:
    task: place
    size: 0.04760145602997716
    facing_deg: 157.4884801568109
    height: null
    tilt_deg: 0.4121267525381489
- id: o1
  type: hairbrush
  at:
  - 0.7656990108895247
  - 0.10051436867616799
  yaw_deg: 23.772272067663657
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.36364540715779237
  - 0.08666358571541039
  yaw_deg: 21.943707185809927
  pictogram:
    task: switch-light
    size: 0.041158171890635364
    facing_deg: 171.2166991351256
    height: null
    tilt_deg: 12.234253353273147
