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
      - 56
      - 113
      - 248
      accent:
      - 126
      - 158
      - 50
      text: null
      seed: 10089171912608700777
  repeat:
  - 9.824304749732315
  - 14.190662416280011
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 168
      - 225
      - 83
      accent:
      - 90
      - 216
      - 248
      text: null
      seed: 7847307661453527028
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.33547251343635365
  diffuse: 0.751324907454439
  direction:
  - -0.5401711014617774
  - -0.24240813475238632
  - -1.0
  gain: 0.7559891516017933
objects:
- id: o0
  type: lamp
  at:
  - 0.44694642936997275
  - -0.022915686120207557
  yaw_deg: -8.683378487867444
  pictogram:
    task: switch-light
    size: 0.0627479949868247
    facing_deg: 183.27270358309707
    height: null
    tilt_deg: 18.354035961303197
- id: o1
  type: book
  at:
  - 0.5553359794078345
  - 0.16124403092057715
  yaw_deg: -25.02984252443469
  pictogram:
    task: hand-over
    size: 0.05745028592816154
    facing_deg: 150.918138546438
    height: null
    tilt_deg: 0.2663057726632223
- id: o2
  type: mug-white
  at:
  - 0.7684096412244534
  - 0.14690825877694022
  yaw_deg: 28.219329189430894
  pictogram:
    task: place
    size: 0.0468129620894834
    facing_deg: 212.29281535239386
    height: null
    tilt_deg: 18.80423941554394
- id: o3
  type: lamp
  at:
  - 0.7873919523382187
  - -0.0805581890815263
  yaw_deg: -26.009052746284908
  pictogram:
    task: switch-light
    size: 0.06950537348388004
    facing_deg: 147.4185361412347
    height: null
    tilt_deg: 16.4016572362417
