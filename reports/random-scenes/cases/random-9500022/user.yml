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
      - 32
      - 241
      - 231
      accent:
      - 99
      - 228
      - 197
      text: null
      seed: 737134837819065703
  repeat:
  - 8.329615745292141
  - 12.031667187644205
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 199
      - 59
      - 122
      accent:
      - 242
      - 194
      - 80
      text: null
      seed: 7129286949196217966
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.27030062391258536
  diffuse: 0.8642306372632346
  direction:
  - -0.3084745911254967
  - 0.47196303581946397
  - -1.0
  gain: 1.1026970182351
objects:
- id: o0
  type: spoon
  at:
  - 0.5236662726204885
  - 0.014801263791278796
  yaw_deg: 1.4534726697812275
  pictogram:
    task: eat
    size: 0.045738913609206566
    facing_deg: 210.51053365357512
    height: null
    tilt_deg: 9.804650135308194
- id: o1
  type: bottle-juice
  at:
  - 0.7010770132631954
  - 0.04465491606735483
  yaw_deg: -24.517083678905497
  pictogram:
    task: place
    size: 0.05900189680905919
    facing_deg: 191.52004746562608
    height: null
    tilt_deg: 11.174253649881965
- id: o2
  type: tea-box
  at:
  - 0.3606195859235884
  - -0.05011164762064455
  yaw_deg: 21.53889966771972
  pictogram:
    task: hand-over
    size: 0.0555840252365533
    facing_deg: 164.9744573051153
    height: null
    tilt_deg: 1.4610857686903067
- id: o3
  type: book
  at:
  - 0.3395826280738151
  - -0.24219544955575795
  yaw_deg: -2.006069745891267
  pictogram:
    task: hand-over
    size: 0.054883217669833784
    facing_deg: 165.85943656722577
    height: null
    tilt_deg: 12.503943186260443
- id: o4
  type: book
  at:
  - 0.8307350651493072
  - -0.37037306461898706
  yaw_deg: 22.928421908304927
  pictogram:
    task: place
    size: 0.05710488186230232
    facing_deg: 182.4671273988824
    height: null
    tilt_deg: 3.4254555396065056
