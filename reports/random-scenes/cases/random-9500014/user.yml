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
  - 2.1573695635809464
  - 3.1162004807280335
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 44
      - 190
      - 228
      accent:
      - 22
      - 225
      - 45
      text: null
      seed: 17315987426281165600
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5020882696236745
  diffuse: 0.8532590588346277
  direction:
  - -0.37815171993508767
  - 0.49709213075679837
  - -1.0
  gain: 0.8858504082619347
objects:
- id: o0
  type: mug-white
  at:
  - 0.8616182668570985
  - -0.38431359766938117
  yaw_deg: 11.1485030697147
  pictogram:
    task: hand-over
    size: 0.0639214913980995
    facing_deg: 153.4315180413561
    height: null
    tilt_deg: 7.417414918115721
- id: o1
  type: apple
  at:
  - 0.7918238188655454
  - 0.16885764732142905
  yaw_deg: 28.477310726411268
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.6272316238611344
  - -0.253048445489112
  yaw_deg: -14.563761997187017
  pictogram:
    task: switch-light
    size: 0.04947133828304269
    facing_deg: 148.66137818807283
    height: null
    tilt_deg: 9.40304124688899
- id: o3
  type: fork
  at:
  - 0.4539827334518518
  - 0.021531300193084493
  yaw_deg: -6.06905972603732
  pictogram:
    task: place
    size: 0.06742318395188536
    facing_deg: 200.10560951237386
    height: null
    tilt_deg: 17.42137978892449
