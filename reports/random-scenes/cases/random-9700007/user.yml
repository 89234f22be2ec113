table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 8.386104663305591
  - 12.113262291441409
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 112
      - 220
      - 113
      accent:
      - 25
      - 88
      - 27
      text: null
      seed: 10071791134509467646
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 240
      - 39
      - 161
      accent:
      - 67
      - 217
      - 64
      text: null
      seed: 14233377008619124402
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.47305129934574003
  diffuse: 0.5777512477522311
  direction:
  - -0.30674949194890466
  - -0.6895658017787771
  - -1.0
  gain: 0.5931343240489017
objects:
- id: o0
  type: plate
  at:
  - 0.8039685836665862
  - -0.36498960025858057
  yaw_deg: -4.872843892650597
  pictogram:
    task: place
    size: 0.05544241442773748
    facing_deg: 169.79441980996668
    height: null
    tilt_deg: 10.685826652061383
- id: o1
  type: spoon
  at:
  - 0.5188516765775321
  - 0.07735971948920853
  yaw_deg: -29.861392666527713
  pictogram:
    task: place
    size: 0.05938052350956352
    facing_deg: 159.97810214185898
    height: null
    tilt_deg: 9.5038766405799
- id: o2
  type: apple
  at:
  - 0.37086319920701494
  - 0.30246926937302576
  yaw_deg: 22.126698974026887
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.7538550793860967
  - -0.1143163122854213
  yaw_deg: 0.9827078067502768
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.8356990861828827
  - 0.43760158995327353
  yaw_deg: 17.12758356660801
  pictogram:
    task: pick
    size: 0.046121672631347005
    facing_deg: 182.908855593228
    height: null
    tilt_deg: 16.457314019949443
- id: o5
  type: bottle-juice
  at:
  - 0.40104508065079425
  - -0.16686492122735475
  yaw_deg: 3.5306867835096085
  pictogram: null
- id: o6
  type: lamp
  at:
  - 0.8697486774541836
  - 0.18453008225458253
  yaw_deg: 29.081331364687422
  pictogram:
    task: switch-light
    size: 0.049525002876854685
    facing_deg: 175.26785561555667
    height: null
    tilt_deg: 1.3307946406421456
