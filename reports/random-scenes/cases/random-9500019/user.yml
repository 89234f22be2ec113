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
  - 5.61433868755628
  - 8.109600326470183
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
      kind: checks
      base:
      - 229
      - 31
      - 36
      accent:
      - 246
      - 183
      - 39
      text: null
      seed: 2272340501948055868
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
  ambient: 0.5466327883240361
  diffuse: 0.5165768432833329
  direction:
  - -0.2737400114478422
  - -0.5979971157095179
  - -1.0
  gain: 1.2859838529962833
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.42754317691469623
  - 0.29612167647823767
  yaw_deg: -13.427644480039397
  pictogram: null
- id: o1
  type: mug-blue
  at:
  - 0.4231351264795556
  - 0.03217073895515661
  yaw_deg: -18.168591971279472
  pictogram:
    task: hand-over
    size: 0.057492988326349116
    facing_deg: 146.46378724100703
    height: null
    tilt_deg: 10.541866689741548
- id: o2
  type: cup-red
  at:
  - 0.7160375461725068
  - 0.2775661842743527
  yaw_deg: -29.64458428895587
  pictogram:
    task: place
    size: 0.0615277780387795
    facing_deg: 178.30056362103488
    height: null
    tilt_deg: 19.972436623878806
- id: o3
  type: spoon
  at:
  - 0.38339134440653716
  - -0.3548387309096704
  yaw_deg: -23.043526725156344
  pictogram:
    task: pick
    size: 0.05037186866267439
    facing_deg: 154.90686423377747
    height: null
    tilt_deg: 16.91495794307732
- id: o4
  type: spoon
  at:
  - 0.8399026942944257
  - 0.07600615562693536
  yaw_deg: 26.006159730924324
  pictogram:
    task: place
    size: 0.0590496202208205
    facing_deg: 171.38600915789567
    height: null
    tilt_deg: 11.691880461656856
