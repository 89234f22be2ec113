table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 8.571760789122674
  - 12.381432250954974
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 164
      - 24
      - 80
      accent:
      - 164
      - 121
      - 101
      text: null
      seed: 11001209631956986639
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
  ambient: 0.41849225274328083
  diffuse: 0.7923423071505484
  direction:
  - 0.4504561599910646
  - -0.6468042924426748
  - -1.0
  gain: 1.0586661818338752
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.3590280959926692
  - 0.2760317341652
  yaw_deg: 24.83810377526825
  pictogram:
    task: pick
    size: 0.06751710343421372
    facing_deg: 191.09288510965695
    height: null
    tilt_deg: 4.785431761784844
- id: o1
  type: apple
  at:
  - 0.7316846797851648
  - -0.33895629008673833
  yaw_deg: 11.598842525508097
  pictogram: null
- id: o2
  type: bottle-juice
  at:
  - 0.3407914128103158
  - -0.3026941448045821
  yaw_deg: 7.39815007163385
  pictogram:
    task: hand-over
    size: 0.043898219389579926
    facing_deg: 166.4077618752805
    height: null
    tilt_deg: 19.617755906554567
- id: o3
  type: hairbrush
  at:
  - 0.7647950084344057
  - -0.12612200655749647
  yaw_deg: -6.586984702955956
  pictogram:
    task: pick
    size: 0.04985126197719018
    facing_deg: 181.3491654270942
    height: null
    tilt_deg: 5.8873050654022885
