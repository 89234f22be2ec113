table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:messi5.jpg
      crop: null
  repeat:
  - 9.08944815406135
  - 13.129202889199727
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 108
      - 143
      - 38
      accent:
      - 158
      - 176
      - 27
      text: null
      seed: 16181303816601842490
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 143
      - 28
      - 152
      accent:
      - 172
      - 235
      - 235
      text: null
      seed: 17505025559811010005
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
  ambient: 0.39773532636361814
  diffuse: 0.5439761709481212
  direction:
  - 0.21718577854304888
  - -0.24712017121003882
  - -1.0
  gain: 0.5239122224682496
objects:
- id: o0
  type: fork
  at:
  - 0.8168452701123491
  - 0.2934072207709294
  yaw_deg: -2.6326857233915
  pictogram:
    task: pick
    size: 0.06057566324886976
    facing_deg: 177.2325968693271
    height: null
    tilt_deg: 12.786597913946803
- id: o1
  type: bottle-water
  at:
  - 0.5349358810464754
  - 0.3428038700240046
  yaw_deg: -24.519780274039856
  pictogram:
    task: pick
    size: 0.06917259998808964
    facing_deg: 161.39512891091826
    height: null
    tilt_deg: 7.529470346896976
- id: o2
  type: book
  at:
  - 0.3878440246051381
  - -0.3521767941629575
  yaw_deg: 18.689971582036662
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.7999491893907431
  - -0.01723872323187834
  yaw_deg: 7.9341035515783815
  pictogram:
    task: hand-over
    size: 0.051638539498869276
    facing_deg: 204.73610218451554
    height: null
    tilt_deg: 15.688963969228173
- id: o4
  type: hairbrush
  at:
  - 0.545422341482979
  - -0.00900546031662639
  yaw_deg: 4.6934140114369995
  pictogram:
    task: brush
    size: 0.05933006242422448
    facing_deg: 159.31279738088293
    height: null
    tilt_deg: 10.60458082764189
- id: o5
  type: plate
  at:
  - 0.5794293663346753
  - -0.31697668711103727
  yaw_deg: -2.538512888327837
  pictogram: null
- id: o6
  type: tea-box
  at:
  - 0.4237934600477308
  - 0.14455257338070995
  yaw_deg: -3.111341849156645
  pictogram: null
- id: o7
  type: plate
  at:
  - 0.7756750607753145
  - -0.35292242818181574
  yaw_deg: -20.521904214556148
  pictogram:
    task: place
    size: 0.0687746865946487
    facing_deg: 148.08040459116182
    height: null
    tilt_deg: 2.6508088798536056
