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
      - 46
      - 174
      accent:
      - 67
      - 70
      - 189
      text: null
      seed: 10735173863997204687
  repeat:
  - 7.759157921052454
  - 11.207672552631323
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 25
      - 164
      - 160
      accent:
      - 219
      - 111
      - 34
      text: null
      seed: 16883988240212932055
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
  ambient: 0.4576924917822362
  diffuse: 0.5648646240852091
  direction:
  - -0.32500180446783666
  - -0.007394773638021213
  - -1.0
  gain: 0.6113066484714524
objects:
- id: o0
  type: mug-white
  at:
  - 0.41392759586631556
  - -0.2069693264559104
  yaw_deg: 5.102372268662364
  pictogram:
    task: place
    size: 0.06313474972286102
    facing_deg: 174.15687129460073
    height: null
    tilt_deg: 15.967893492425178
- id: o1
  type: book
  at:
  - 0.42318523119400064
  - 0.07456926777650726
  yaw_deg: -23.152684885750226
  pictogram:
    task: pick
    size: 0.060469099569079525
    facing_deg: 182.67010068250897
    height: null
    tilt_deg: 4.830327608250604
- id: o2
  type: hairbrush
  at:
  - 0.6034817893482957
  - -0.0686610770806774
  yaw_deg: -1.1969492887730304
  pictogram:
    task: pick
    size: 0.06948275679597016
    facing_deg: 160.74559928881396
    height: null
    tilt_deg: 9.826532361106214
- id: o3
  type: fork
  at:
  - 0.6087529310476912
  - 0.31556465858481914
  yaw_deg: 8.585173797001467
  pictogram:
    task: pick
    size: 0.04589802008251503
    facing_deg: 169.82681019123953
    height: null
    tilt_deg: 14.548592827002667
- id: o4
  type: apple
  at:
  - 0.8665343041726656
  - 0.08040182806531906
  yaw_deg: 26.691677454837375
  pictogram: null
- id: o5
  type: bottle-water
  at:
  - 0.4833378098709721
  - -0.39993580637281506
  yaw_deg: -9.435237800698857
  pictogram: null
- id: o6
  type: mug-blue
  at:
  - 0.880084772095032
  - 0.36345415399049164
  yaw_deg: 3.2882932668772185
  pictogram:
    task: drink
    size: 0.06677522349561524
    facing_deg: 213.4845943021432
    height: null
    tilt_deg: 2.5048304764324048
