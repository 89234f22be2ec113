table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 8.352892518477187
  - 12.065289193355937
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 200
      - 81
      - 55
      accent:
      - 208
      - 202
      - 206
      text: null
      seed: 3389717998654199007
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 55
      - 51
      - 55
      accent:
      - 141
      - 74
      - 138
      text: null
      seed: 3146650952744275052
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
  ambient: 0.44774965258144706
  diffuse: 0.4513585010060775
  direction:
  - -0.2776487601973887
  - 0.02612519055903384
  - -1.0
  gain: 1.0399609592730552
objects:
- id: o0
  type: hairbrush
  at:
  - 0.5146503044868421
  - 0.3406049576405355
  yaw_deg: 10.394679652121866
  pictogram:
    task: pick
    size: 0.05735599652400089
    facing_deg: 168.12951559316772
    height: null
    tilt_deg: 10.119252279455125
- id: o1
  type: tea-box
  at:
  - 0.5845559778072572
  - -0.3600214247594834
  yaw_deg: 17.679395079047616
  pictogram: null
- id: o2
  type: book
  at:
  - 0.8024399446716826
  - 0.1623929406566731
  yaw_deg: 4.8513124741553
  pictogram:
    task: place
    size: 0.06631639262810961
    facing_deg: 150.87020806103988
    height: null
    tilt_deg: 18.236209761832235
- id: o3
  type: tea-box
  at:
  - 0.7303295955227388
  - -0.20521568975525525
  yaw_deg: -12.414136635836183
  pictogram:
    task: pick
    size: 0.04843153487271503
    facing_deg: 153.77539030789484
    height: null
    tilt_deg: 17.621121552046134
