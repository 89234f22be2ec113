table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 92
      - 187
      - 44
      accent:
      - 183
      - 117
      - 238
      text: null
      seed: 4789281764798455307
  repeat:
  - 5.229068978029739
  - 7.553099634931845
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
      - 175
      - 125
      - 148
      accent:
      - 125
      - 98
      - 90
      text: null
      seed: 13434672492037197359
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5462804483791628
  diffuse: 0.3663270048400724
  direction:
  - -0.011683818742972418
  - -0.04778478177676715
  - -1.0
  gain: 0.9337663877009892
objects:
- id: o0
  type: apple
  at:
  - 0.3337906483079118
  - 0.14856600977066403
  yaw_deg: 21.51047054169861
  pictogram: null
- id: o1
  type: fork
  at:
  - 0.38068789077772014
  - 0.43706820073035985
  yaw_deg: -1.9616804147432703
  pictogram: null
- id: o2
  type: bottle-juice
  at:
  - 0.7063283719948565
  - -0.17156456533376596
  yaw_deg: -10.895992655692623
  pictogram:
    task: hand-over
    size: 0.05918980256323954
    facing_deg: 145.0869765457045
    height: null
    tilt_deg: 17.207380686934357
- id: o3
  type: mug-blue
  at:
  - 0.7384773070015112
  - 0.3008689028079684
  yaw_deg: 26.252742733222775
  pictogram:
    task: place
    size: 0.061084698917145464
    facing_deg: 171.92241052652312
    height: null
    tilt_deg: 0.8767760524353108
- id: o4
  type: apple
  at:
  - 0.8922056274909616
  - 0.1256117931584729
  yaw_deg: 17.376596297292615
  pictogram: null
- id: o5
  type: spoon
  at:
  - 0.49790406491282296
  - -0.21991190145047745
  yaw_deg: 2.710798020056501
  pictogram:
    task: eat
    size: 0.04467878406196722
    facing_deg: 179.815816864179
    height: null
    tilt_deg: 18.276173147051907
- id: o6
  type: spoon
  at:
  - 0.6370093664721524
  - 0.013721786183923524
  yaw_deg: 19.06081152775166
  pictogram:
    task: place
    size: 0.06080487387121497
    facing_deg: 191.17340575918638
    height: null
    tilt_deg: 11.853185622064025
- id: o7
  type: spoon
  at:
  - 0.3469098757661023
  - -0.35227117269344144
  yaw_deg: -1.4819090983272467
  pictogram:
    task: place
    size: 0.04494925751701198
    facing_deg: 160.67794678702927
    height: null
    tilt_deg: 5.856537591096869
