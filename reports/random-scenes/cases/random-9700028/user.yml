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
      - 226
      - 105
      - 44
      accent:
      - 98
      - 69
      - 63
      text: null
      seed: 14092853154180656533
  repeat:
  - 4.55637317673297
  - 6.581427921947624
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 63
      - 29
      - 48
      accent:
      - 26
      - 57
      - 190
      text: null
      seed: 4359759319538474726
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
  ambient: 0.4915728200605799
  diffuse: 0.7607499067657024
  direction:
  - -0.04257330747922272
  - -0.06312225149100392
  - -1.0
  gain: 0.8359283904053115
objects:
- id: o0
  type: fork
  at:
  - 0.5754355261053213
  - -0.30542174578032566
  yaw_deg: -24.347754939709375
  pictogram: null
- id: o1
  type: mug-white
  at:
  - 0.3363328882153013
  - 0.0344907653087418
  yaw_deg: 29.92581326281877
  pictogram:
    task: pick
    size: 0.06969537906651432
    facing_deg: 159.65223994308002
    height: null
    tilt_deg: 10.347567759377426
- id: o2
  type: plate
  at:
  - 0.5787967759104455
  - 0.0883624088951752
  yaw_deg: 12.038485390110246
  pictogram:
    task: pick
    size: 0.044569063530380516
    facing_deg: 197.08665741601033
    height: null
    tilt_deg: 2.2196219788014337
- id: o3
  type: fork
  at:
  - 0.6052295008430194
  - 0.25132970288954803
  yaw_deg: 21.035584609735537
  pictogram:
    task: pick
    size: 0.05223390508084756
    facing_deg: 202.90988177679577
    height: null
    tilt_deg: 9.546515838049686
- id: o4
  type: bottle-juice
  at:
  - 0.8012709039021357
  - -0.3954439642730358
  yaw_deg: -21.034559200451373
  pictogram:
    task: pick
    size: 0.04573034887777097
    facing_deg: 201.61495627381203
    height: null
    tilt_deg: 5.005028529692974
- id: o5
  type: plate
  at:
  - 0.43084895635457254
  - 0.3786884795361834
  yaw_deg: 12.04192482307996
  pictogram:
    task: pick
    size: 0.04403419863411098
    facing_deg: 209.8138653612599
    height: null
    tilt_deg: 4.518401751867156
- id: o6
  type: spoon
  at:
  - 0.32906090817867095
  - -0.2826227342347427
  yaw_deg: -18.497033447770576
  pictogram:
    task: pick
    size: 0.05819052048705453
    facing_deg: 151.8897435020698
    height: null
    tilt_deg: 2.5419719837546007
