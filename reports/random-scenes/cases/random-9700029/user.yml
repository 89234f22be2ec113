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
      - 75
      - 78
      - 107
      accent:
      - 166
      - 86
      - 182
      text: null
      seed: 3251041219257390540
  repeat:
  - 7.151807715543891
  - 10.330388922452286
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 225
      - 206
      - 69
      accent:
      - 152
      - 61
      - 157
      text: null
      seed: 1045167144094692522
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
  ambient: 0.6970738725407071
  diffuse: 0.6127533065358215
  direction:
  - -0.24440059143141968
  - -0.3131478052024669
  - -1.0
  gain: 0.6136886573993771
objects:
- id: o0
  type: mug-white
  at:
  - 0.828901878442861
  - -0.4529234869418277
  yaw_deg: 11.189095889284324
  pictogram:
    task: place
    size: 0.06232189620076882
    facing_deg: 172.1929793553123
    height: null
    tilt_deg: 11.300392827705306
- id: o1
  type: apple
  at:
  - 0.6822454355127837
  - 0.2466897048687037
  yaw_deg: 20.41221121765085
  pictogram: null
- id: o2
  type: apple
  at:
  - 0.7792644982235912
  - -0.0873257873208027
  yaw_deg: 16.01009302516089
  pictogram: null
- id: o3
  type: mug-white
  at:
  - 0.5222290957820457
  - 0.06103824830996851
  yaw_deg: 27.954982304429194
  pictogram:
    task: hand-over
    size: 0.05909189874567148
    facing_deg: 173.7974686512261
    height: null
    tilt_deg: 15.409883150462015
- id: o4
  type: cup-red
  at:
  - 0.6793395197898483
  - -0.3239098526860157
  yaw_deg: -9.949163106323464
  pictogram: null
- id: o5
  type: bottle-juice
  at:
  - 0.3537721685977224
  - -0.0022763934520022566
  yaw_deg: -29.238421123902608
  pictogram:
    task: hand-over
    size: 0.051653316569853405
    facing_deg: 163.37936468379527
    height: null
    tilt_deg: 17.59666698538604
