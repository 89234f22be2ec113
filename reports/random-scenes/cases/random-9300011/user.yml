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
      - 214
      - 97
      - 188
      accent:
      - 185
      - 121
      - 150
      text: null
      seed: 13166454585652143234
  repeat:
  - 7.692529902926331
  - 11.111432082004702
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 160
      - 206
      - 43
      accent:
      - 237
      - 119
      - 170
      text: null
      seed: 16960526000269031924
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 70
      - 46
      - 24
      accent:
      - 169
      - 237
      - 108
      text: null
      seed: 8532385731512554119
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3342597137444004
  diffuse: 0.6600562592337494
  direction:
  - -0.22636077219157724
  - 0.7950521035946838
  - -1.0
  gain: 0.614157818090077
objects:
- id: o0
  type: spoon
  at:
  - 0.37740734151279287
  - 0.1810983564852955
  yaw_deg: -8.281242782869114
  pictogram:
    task: pick
    size: 0.05351981940383593
    facing_deg: 172.2690264349781
    height: null
    tilt_deg: 0.9996131418199727
- id: o1
  type: spoon
  at:
  - 0.7648356073978897
  - 0.4542728715414963
  yaw_deg: -14.507654878578492
  pictogram:
    task: pick
    size: 0.050095526476975044
    facing_deg: 168.84830934267183
    height: null
    tilt_deg: 9.966409804406716
- id: o2
  type: lamp
  at:
  - 0.7645073250766979
  - -0.2297312041347513
  yaw_deg: -8.062826674678316
  pictogram:
    task: drink
    size: 0.044022104809921137
    facing_deg: 211.5607713222229
    height: null
    tilt_deg: 2.133957348278166
