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
  - 8.48943811921813
  - 12.262521727759522
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 81
      - 20
      - 126
      accent:
      - 85
      - 152
      - 73
      text: null
      seed: 5207786670553246226
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4967969113074881
  diffuse: 0.3556066250634897
  direction:
  - 0.08802103280460893
  - 0.21942042615802348
  - -1.0
  gain: 0.6282862087087607
objects:
- id: o0
  type: mug-blue
  at:
  - 0.868615599620792
  - -0.01935915220002098
  yaw_deg: -22.38939776813261
  pictogram:
    task: switch-light
    size: 0.04709657782887482
    facing_deg: 209.42180876439994
    height: null
    tilt_deg: 16.322839748059423
- id: o1
  type: book
  at:
  - 0.9047817720813778
  - -0.2562366804710949
  yaw_deg: -11.22703938634309
  pictogram:
    task: scratch
    size: 0.056544891200422734
    facing_deg: 161.32794703952845
    height: null
    tilt_deg: 17.129474557927217
- id: o2
  type: bottle-juice
  at:
  - 0.4362209342983366
  - 0.4324030204064519
  yaw_deg: 17.664641704827126
  pictogram: null
- id: o3
  type: plate
  at:
  - 0.7049476258277712
  - -0.19014239458686114
  yaw_deg: -28.799260529494425
  pictogram:
    task: fill-cup
    size: 0.04359229658727133
    facing_deg: 175.1134053885808
    height: null
    tilt_deg: 18.422065790114598
- id: o4
  type: bottle-water
  at:
  - 0.3243523530288352
  - 0.2954703098853017
  yaw_deg: -2.470682046613902
  pictogram:
    task: switch-light
    size: 0.048909158140998985
    facing_deg: 164.55913529914974
    height: null
    tilt_deg: 3.4108734564826193
