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
      - 128
      - 180
      - 21
      accent:
      - 167
      - 134
      - 160
      text: null
      seed: 13132144447249347698
  repeat:
  - 4.852334000360305
  - 7.008926889409328
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 175
      - 97
      - 134
      accent:
      - 88
      - 188
      - 130
      text: null
      seed: 31609459406490709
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
  ambient: 0.38952249004455936
  diffuse: 0.7480857986953255
  direction:
  - 0.25666236706865386
  - 0.08600954645087067
  - -1.0
  gain: 1.0253920259648783
objects:
- id: o0
  type: plate
  at:
  - 0.7178916505504033
  - 0.15505512690236456
  yaw_deg: 0.633670803512075
  pictogram:
    task: fill-cup
    size: 0.05874783639022572
    facing_deg: 154.80008188805533
    height: null
    tilt_deg: 1.5821584205334016
- id: o1
  type: mug-blue
  at:
  - 0.8833867539953679
  - 0.40754222632711684
  yaw_deg: 15.311961170557545
  pictogram: null
- id: o2
  type: cup-red
  at:
  - 0.3341677325637771
  - 0.3572678187192331
  yaw_deg: 22.202375096475407
  pictogram: null
- id: o3
  type: spoon
  at:
  - 0.551084053559608
  - 0.138142367174207
  yaw_deg: 4.520388368750915
  pictogram:
    task: drink
    size: 0.06747925498908677
    facing_deg: 182.5768616623512
    height: null
    tilt_deg: 4.332146370639096
- id: o4
  type: fork
  at:
  - 0.6833904423806464
  - 0.4257609007934477
  yaw_deg: -22.96110337328581
  pictogram:
    task: fill-cup
    size: 0.060447695849036684
    facing_deg: 203.95698868608207
    height: null
    tilt_deg: 6.544022412720665
