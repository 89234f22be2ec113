table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 132
      - 231
      - 128
      accent:
      - 21
      - 34
      - 101
      text: null
      seed: 13723748179828185814
  repeat:
  - 8.183224006328082
  - 11.820212453585007
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 211
      - 226
      - 60
      accent:
      - 241
      - 91
      - 55
      text: null
      seed: 3395093865805018125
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
  ambient: 0.46978568408906834
  diffuse: 0.6247581912595276
  direction:
  - 0.540411848643944
  - -0.010791027192704639
  - -1.0
  gain: 0.4936295351080443
objects:
- id: o0
  type: plate
  at:
  - 0.515676376981598
  - 0.14242757847644053
  yaw_deg: 12.847785156241983
  pictogram:
    task: eat
    size: 0.06185401078217687
    facing_deg: 196.70721256215813
    height: null
    tilt_deg: 15.880990423386937
- id: o1
  type: apple
  at:
  - 0.5697401413049478
  - -0.23898844002522251
  yaw_deg: 9.63956773107222
  pictogram: null
- id: o2
  type: spoon
  at:
  - 0.8317538270122635
  - -0.3013626703589407
  yaw_deg: 22.534333757142036
  pictogram:
    task: eat
    size: 0.0446391077185683
    facing_deg: 167.45800114096008
    height: null
    tilt_deg: 5.1057907479489195
- id: o3
  type: lamp
  at:
  - 0.3986371644084885
  - 0.010793193108024735
  yaw_deg: 21.627152498945854
  pictogram:
    task: switch-light
    size: 0.06410088516681225
    facing_deg: 177.65656249913545
    height: null
    tilt_deg: 3.3062994782290422
- id: o4
  type: apple
  at:
  - 0.7333346363265834
  - 0.4166730530862662
  yaw_deg: -10.133219833510005
  pictogram: null
