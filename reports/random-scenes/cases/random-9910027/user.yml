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
      - 148
      - 237
      - 231
      accent:
      - 195
      - 73
      - 196
      text: null
      seed: 7719190454474506729
  repeat:
  - 6.926852458761967
  - 10.005453551545063
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 90
      - 87
      - 181
      accent:
      - 220
      - 188
      - 23
      text: null
      seed: 1865520659708187251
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
  ambient: 0.6168770403143382
  diffuse: 0.37061751269335413
  direction:
  - -0.3436842283379267
  - -0.08951111107467857
  - -1.0
  gain: 0.881832861208802
objects:
- id: o0
  type: bottle-water
  at:
  - 0.8577175348902883
  - -0.023148271856512005
  yaw_deg: -8.09076588848309
  pictogram:
    task: place
    size: 0.06023520508455833
    facing_deg: 210.9468253151112
    height: null
    tilt_deg: 4.7662075350196575
- id: o1
  type: cup-red
  at:
  - 0.37108422791416884
  - -0.10096905644714448
  yaw_deg: 1.4763140927949827
  pictogram:
    task: place
    size: 0.04348075318581301
    facing_deg: 160.12910611563203
    height: null
    tilt_deg: 3.9216709039137587
- id: o2
  type: cup-red
  at:
  - 0.5721283940299245
  - -0.4483533817723835
  yaw_deg: 15.05947403904964
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.792406233616463
  - -0.28590286147028765
  yaw_deg: -6.100038534463906
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.8004645356968572
  - 0.38416212191642585
  yaw_deg: -5.368772243659269
  pictogram:
    task: place
    size: 0.04228497124588704
    facing_deg: 205.5085141378913
    height: null
    tilt_deg: 10.176361372924717
- id: o5
  type: fork
  at:
  - 0.34701970356113704
  - -0.31961586829840655
  yaw_deg: -17.278507146108563
  pictogram:
    task: place
    size: 0.06514917771091702
    facing_deg: 161.99520971574225
    height: null
    tilt_deg: 1.207116082960904
