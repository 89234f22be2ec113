table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 2.6576067635289373
  - 3.838765325097354
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 60
      - 169
      - 157
      accent:
      - 226
      - 143
      - 178
      text: null
      seed: 5748066177542372643
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 56
      - 54
      - 122
      accent:
      - 170
      - 245
      - 194
      text: null
      seed: 9134678840059411145
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.483682590806405
  diffuse: 0.7351726768164699
  direction:
  - 0.3146474057209432
  - -0.36263271979704187
  - -1.0
  gain: 0.9359434388934907
objects:
- id: o0
  type: lamp
  at:
  - 0.43417856571429425
  - -0.14441540504963438
  yaw_deg: -22.580829075170588
  pictogram:
    task: switch-light
    size: 0.05156406614621313
    facing_deg: 170.8641866565693
    height: null
    tilt_deg: 14.992216555122866
- id: o1
  type: fork
  at:
  - 0.8847866610066357
  - -0.21678981278966272
  yaw_deg: 10.474891355979608
  pictogram:
    task: eat
    size: 0.06769810682556571
    facing_deg: 194.92770271049278
    height: null
    tilt_deg: 15.062281678376452
- id: o2
  type: plate
  at:
  - 0.38459025254182
  - -0.3486539478411086
  yaw_deg: -12.064358936434246
  pictogram:
    task: place
    size: 0.06788210910090739
    facing_deg: 146.06715977297233
    height: null
    tilt_deg: 14.22907190798194
- id: o3
  type: tea-box
  at:
  - 0.35873355106075117
  - 0.3694828433834575
  yaw_deg: 22.52108959069247
  pictogram:
    task: pick
    size: 0.06301623168111078
    facing_deg: 195.49252233567108
    height: null
    tilt_deg: 7.286446558411597
- id: o4
  type: tea-box
  at:
  - 0.38816454529411903
  - 0.037363716214559785
  yaw_deg: -1.5920041687950288
  pictogram:
    task: place
    size: 0.060495734787110705
    facing_deg: 151.94085973483544
    height: null
    tilt_deg: 19.183901737929318
