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
      - 222
      - 233
      - 103
      accent:
      - 155
      - 97
      - 50
      text: null
      seed: 2030607769328780849
  repeat:
  - 5.858653458088369
  - 8.462499439460979
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 176
      - 90
      - 190
      accent:
      - 185
      - 98
      - 71
      text: null
      seed: 5802922753856943435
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
  ambient: 0.4913333638309755
  diffuse: 0.477916573833895
  direction:
  - 0.5284061498705055
  - 0.6012359629143498
  - -1.0
  gain: 0.8264734646671106
objects:
- id: o0
  type: bottle-water
  at:
  - 0.5424263332739588
  - 0.15216522522856402
  yaw_deg: 12.455374813423958
  pictogram:
    task: pick
    size: 0.045536718601068185
    facing_deg: 184.61330526003792
    height: null
    tilt_deg: 13.310347426277179
- id: o1
  type: spoon
  at:
  - 0.7149652333482354
  - -0.4225096850436807
  yaw_deg: 23.41272025385495
  pictogram:
    task: pick
    size: 0.05724005246395197
    facing_deg: 173.16636378775252
    height: null
    tilt_deg: 6.391354081616258
- id: o2
  type: book
  at:
  - 0.4596587074051406
  - 0.4460338819449035
  yaw_deg: 25.842551914633454
  pictogram:
    task: place
    size: 0.05652645806383577
    facing_deg: 166.32795313573465
    height: null
    tilt_deg: 4.422431570446901
- id: o3
  type: bottle-juice
  at:
  - 0.5445415611278166
  - -0.42646770184514227
  yaw_deg: 22.811359520283517
  pictogram:
    task: pick
    size: 0.06154484353278643
    facing_deg: 192.0152586193181
    height: null
    tilt_deg: 17.08238169813046
- id: o4
  type: bottle-water
  at:
  - 0.32820016224195064
  - 0.2820329249668067
  yaw_deg: -17.03623534697755
  pictogram:
    task: place
    size: 0.057170036770523236
    facing_deg: 152.93612179200153
    height: null
    tilt_deg: 2.2826639733818332
- id: o5
  type: apple
  at:
  - 0.7037791423369718
  - -0.1725821728505027
  yaw_deg: 17.52245769069036
  pictogram: null
- id: o6
  type: mug-blue
  at:
  - 0.7864105607918431
  - 0.09761577566042803
  yaw_deg: -18.236853134869634
  pictogram:
    task: drink
    size: 0.06941385526615676
    facing_deg: 207.4414921400857
    height: null
    tilt_deg: 4.027688152701541
- id: o7
  type: mug-blue
  at:
  - 0.34842282225047305
  - -0.3132085561108244
  yaw_deg: 6.671039124435737
  pictogram:
    task: place
    size: 0.06741801225667649
    facing_deg: 176.30505071295485
    height: null
    tilt_deg: 10.512132345002607
