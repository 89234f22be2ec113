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
      - 209
      - 41
      - 190
      accent:
      - 63
      - 48
      - 241
      text: null
      seed: 8241510635931678316
  repeat:
  - 9.448586092460825
  - 13.647957689110083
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
      - 112
      - 207
      - 233
      accent:
      - 45
      - 86
      - 30
      text: null
      seed: 105678604409793962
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
  ambient: 0.5260089801056462
  diffuse: 0.6720329634144991
  direction:
  - -0.060374396328536806
  - 0.7444368531525711
  - -1.0
  gain: 0.7854998294696531
objects:
- id: o0
  type: apple
  at:
  - 0.8598134856239887
  - -0.41118549839048363
  yaw_deg: -15.339176913316486
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.8443478837554693
  - 0.41300281097427655
  yaw_deg: -2.1494562605558016
  pictogram:
    task: pick
    size: 0.0412954674902946
    facing_deg: 212.83245697172705
    height: null
    tilt_deg: 14.419913457772786
- id: o2
  type: apple
  at:
  - 0.6790652978135273
  - 0.44606551460420935
  yaw_deg: 18.823030012782766
  pictogram: null
- id: o3
  type: spoon
  at:
  - 0.6310042561550508
  - -0.3670007897761023
  yaw_deg: 19.84634733195216
  pictogram:
    task: eat
    size: 0.057540145547162844
    facing_deg: 179.21346704922823
    height: null
    tilt_deg: 14.243466544378398
- id: o4
  type: book
  at:
  - 0.598356409651345
  - -0.20498622294665694
  yaw_deg: 15.03925799401992
  pictogram:
    task: place
    size: 0.049635857822444486
    facing_deg: 150.02859376829787
    height: null
    tilt_deg: 12.834070487071507
