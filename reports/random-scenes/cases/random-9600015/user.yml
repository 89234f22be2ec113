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
  - 6.970520300457411
  - 10.068529322882927
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 132
      - 27
      - 92
      accent:
      - 55
      - 136
      - 190
      text: null
      seed: 8786159724754049347
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 44
      - 42
      - 37
      accent:
      - 42
      - 214
      - 199
      text: null
      seed: 11460374369064465508
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.7013035044650215
  diffuse: 0.6117568543348306
  direction:
  - -0.6313546770718222
  - 0.48308873041376543
  - -1.0
  gain: 0.8307758348105714
objects:
- id: o0
  type: mug-white
  at:
  - 0.48035267690686767
  - 0.2748568271957037
  yaw_deg: 22.20998738328276
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.8955893614612841
  - 0.22253234576778738
  yaw_deg: -7.181883179904943
  pictogram: null
- id: o2
  type: fork
  at:
  - 0.5389499197191469
  - -0.20467342673589864
  yaw_deg: 16.287240260440583
  pictogram:
    task: pick
    size: 0.05231887870892578
    facing_deg: 145.0304399685545
    height: null
    tilt_deg: 16.476748516309026
- id: o3
  type: plate
  at:
  - 0.6392051224170954
  - 0.2373808865233059
  yaw_deg: -13.48070139617828
  pictogram: null
- id: o4
  type: fork
  at:
  - 0.8432537843941075
  - -0.238942060136211
  yaw_deg: -16.249838440328407
  pictogram:
    task: place
    size: 0.04192819422365182
    facing_deg: 201.78150538677755
    height: null
    tilt_deg: 14.640892650878182
- id: o5
  type: apple
  at:
  - 0.6617854592344672
  - 0.40618553409131714
  yaw_deg: 9.016606710070093
  pictogram: null
- id: o6
  type: tea-box
  at:
  - 0.4097834759763309
  - -0.05714395505793904
  yaw_deg: 10.351595099254524
  pictogram:
    task: pick
    size: 0.042815426188484544
    facing_deg: 175.25162889950465
    height: null
    tilt_deg: 3.2129135165490608
- id: o7
  type: cup-red
  at:
  - 0.35871627223924174
  - -0.21486552154646424
  yaw_deg: 10.513705393811307
  pictogram:
    task: hand-over
    size: 0.05276222287368553
    facing_deg: 171.66490751127466
    height: null
    tilt_deg: 8.044321407198165
