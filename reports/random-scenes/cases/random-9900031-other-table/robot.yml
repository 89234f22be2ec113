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
  - 2.075732072768446
  - 2.9982796606655326
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 177
      - 135
      - 79
      accent:
      - 112
      - 135
      - 112
      text: null
      seed: 3040320876803873928
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4645600699071653
  diffuse: 0.7003420227742527
  direction:
  - -0.002036103794392452
  - 0.2828757510550375
  - -1.0
  gain: 0.8148824444960578
objects:
- id: o0
  type: fork
  at:
  - 0.436927595024243
  - -0.01796516620029234
  yaw_deg: -6.948846061095818
  pictogram:
    task: pick
    size: 0.04414167231340561
    facing_deg: 170.01017866834957
    height: null
    tilt_deg: 1.4392898529043574
- id: o1
  type: mug-white
  at:
  - 0.7609202977540116
  - -0.13340061261329203
  yaw_deg: 21.94858580894938
  pictogram:
    task: scratch
    size: 0.0665401299539169
    facing_deg: 163.89050376697293
    height: null
    tilt_deg: 19.105909880006248
- id: o2
  type: book
  at:
  - 0.5831737270413264
  - 0.18080525063042874
  yaw_deg: 17.076054998165446
  pictogram: null
- id: o3
  type: spoon
  at:
  - 0.5348062298418876
  - -0.2609229644801427
  yaw_deg: -18.00068390714412
  pictogram:
    task: scratch
    size: 0.045391078793554494
    facing_deg: 185.84318082123383
    height: null
    tilt_deg: 11.852351800144657
- id: o4
  type: mug-blue
  at:
  - 0.7524880290154357
  - -0.3058583355599732
  yaw_deg: 22.427415032410387
  pictogram: null
