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
  - 4.290371686497764
  - 6.197203547163436
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 107
      - 85
      - 221
      accent:
      - 150
      - 125
      - 151
      text: null
      seed: 737877911421706532
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 47
      - 98
      - 206
      accent:
      - 235
      - 156
      - 49
      text: null
      seed: 876820284597999336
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
  ambient: 0.34023562290502873
  diffuse: 0.7312996450540357
  direction:
  - 0.4489044032025784
  - 0.15566772923475725
  - -1.0
  gain: 1.4026639868055994
objects:
- id: o0
  type: tea-box
  at:
  - 0.3823371316471962
  - 0.2536618607032322
  yaw_deg: -17.77747123457125
  pictogram:
    task: place
    size: 0.04561955841023306
    facing_deg: 186.5557745772131
    height: null
    tilt_deg: 1.933377312487492
- id: o1
  type: cup-red
  at:
  - 0.8498981429898246
  - 0.00357504033287146
  yaw_deg: 2.537709091769912
  pictogram:
    task: hand-over
    size: 0.05321983189528277
    facing_deg: 197.36867260965064
    height: null
    tilt_deg: 17.186099972233542
- id: o2
  type: mug-white
  at:
  - 0.5743942821532071
  - -0.26094965698378386
  yaw_deg: -22.610950763201515
  pictogram:
    task: drink
    size: 0.06171702400657913
    facing_deg: 172.05728162193668
    height: null
    tilt_deg: 8.029596993616458
- id: o3
  type: fork
  at:
  - 0.7652651038631766
  - -0.36485992807116113
  yaw_deg: -7.358147686151337
  pictogram:
    task: eat
    size: 0.04498977551645296
    facing_deg: 157.70909814780384
    height: null
    tilt_deg: 16.328888474260154
- id: o4
  type: tea-box
  at:
  - 0.5096933634969489
  - 0.4337482670057634
  yaw_deg: 28.97055923523469
  pictogram:
    task: hand-over
    size: 0.045365187493671626
    facing_deg: 168.30850247503435
    height: null
    tilt_deg: 0.24820644209433862
- id: o5
  type: bottle-water
  at:
  - 0.45929637762047326
  - -0.41227711731540995
  yaw_deg: -14.706376042561935
  pictogram:
    task: place
    size: 0.05948584124664553
    facing_deg: 198.18358414285285
    height: null
    tilt_deg: 1.4585744878190798
- id: o6
  type: fork
  at:
  - 0.3553066452258748
  - -0.07575161153120753
  yaw_deg: 22.763293109120724
  pictogram:
    task: pick
    size: 0.04134675826405538
    facing_deg: 191.2305591569142
    height: null
    tilt_deg: 4.797094478951376
