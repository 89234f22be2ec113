table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 6.782670277016997
  - 9.797190400135664
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 45
      - 149
      - 182
      accent:
      - 120
      - 195
      - 67
      text: null
      seed: 15272596343739314099
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 69
      - 25
      - 191
      accent:
      - 233
      - 156
      - 96
      text: null
      seed: 7585429805832443577
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6089702181320679
  diffuse: 0.45673517333287833
  direction:
  - 0.1262459586256789
  - -0.027453584579830825
  - -1.0
  gain: 0.7131679002155216
objects:
- id: o0
  type: hairbrush
  at:
  - 0.6127461384863218
  - -0.03148578650593272
  yaw_deg: -17.481796211236077
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.5872451943859188
  - 0.3168453787479149
  yaw_deg: 24.787884374408343
  pictogram:
    task: stop
    size: 0.043194256429321023
    facing_deg: 204.0688150222228
    height: null
    tilt_deg: 2.224414534498207
- id: o2
  type: bottle-water
  at:
  - 0.8390467171232838
  - 0.17517275620240344
  yaw_deg: 1.1775833935104956
  pictogram: null
- id: o3
  type: book
  at:
  - 0.8702638814565455
  - -0.09330163151191435
  yaw_deg: 27.925820530147035
  pictogram:
    task: drink
    size: 0.04390459066180192
    facing_deg: 147.41305082341293
    height: null
    tilt_deg: 7.274584547285388
- id: o4
  type: mug-blue
  at:
  - 0.42081156433079603
  - -0.40808180845029096
  yaw_deg: 9.419313743586734
  pictogram:
    task: scratch
    size: 0.060442605977167746
    facing_deg: 188.418176025438
    height: null
    tilt_deg: 6.715730189136906
- id: o5
  type: plate
  at:
  - 0.7660363538129168
  - -0.22598530694656446
  yaw_deg: -28.769914820853906
  pictogram:
    task: hand-over
    size: 0.04662365074406799
    facing_deg: 196.90499519134704
    height: null
    tilt_deg: 2.4812178370810667
