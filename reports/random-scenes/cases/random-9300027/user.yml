table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 5.316707417839675
  - 7.679688492435086
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 211
      - 123
      - 54
      accent:
      - 143
      - 221
      - 243
      text: null
      seed: 10092320789335644279
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 201
      - 155
      - 62
      accent:
      - 190
      - 31
      - 116
      text: null
      seed: 7728189742614010873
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
  ambient: 0.4411784989878648
  diffuse: 0.8368004172489272
  direction:
  - 0.7332205102546325
  - -0.38100090148462906
  - -1.0
  gain: 0.981340833418506
objects:
- id: o0
  type: plate
  at:
  - 0.5733305783837311
  - 0.1342433703487064
  yaw_deg: 23.457749511111558
  pictogram:
    task: fill-cup
    size: 0.05356402173933296
    facing_deg: 145.9632462877031
    height: null
    tilt_deg: 3.8784290804494814
- id: o1
  type: tea-box
  at:
  - 0.493922457797485
  - -0.07014941003333264
  yaw_deg: -21.480640039184003
  pictogram:
    task: hand-over
    size: 0.04986131375534009
    facing_deg: 171.49511879644348
    height: null
    tilt_deg: 8.101289316600768
- id: o2
  type: hairbrush
  at:
  - 0.785894101828182
  - -0.0921558908752179
  yaw_deg: -9.121056692777472
  pictogram:
    task: place
    size: 0.04403264974373962
    facing_deg: 185.50267903162427
    height: null
    tilt_deg: 5.033821803198895
- id: o3
  type: plate
  at:
  - 0.7567037738497514
  - 0.35695514004513496
  yaw_deg: -29.503084113192138
  pictogram:
    task: eat
    size: 0.06774785891155344
    facing_deg: 155.49432259686407
    height: null
    tilt_deg: 11.949244119971327
- id: o4
  type: apple
  at:
  - 0.491253310396506
  - 0.42869467178653076
  yaw_deg: 8.914375933594698
  pictogram: null
- id: o5
  type: bottle-juice
  at:
  - 0.7193005817756236
  - -0.4058760164962574
  yaw_deg: -28.37616943055021
  pictogram: null
- id: o6
  type: plate
  at:
  - 0.3993500804259976
  - -0.2956933108672493
  yaw_deg: -3.786236732782026
  pictogram:
    task: hand-over
    size: 0.059555108417981936
    facing_deg: 190.77131217514153
    height: null
    tilt_deg: 13.52628673185961
- id: o7
  type: lamp
  at:
  - 0.8687868553349202
  - 0.06601910545174104
  yaw_deg: 25.08182849673394
  pictogram:
    task: fill-cup
    size: 0.05802083964723252
    facing_deg: 180.43078292804734
    height: null
    tilt_deg: 18.826582869362273
