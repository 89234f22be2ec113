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
  - 3.836894027280902
  - 5.54218026162797
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 98
      - 184
      - 152
      accent:
      - 144
      - 231
      - 92
      text: null
      seed: 6535594224217453676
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
  ambient: 0.6652313735953833
  diffuse: 0.5916482790867275
  direction:
  - -0.5314276425878208
  - 0.09847067022043776
  - -1.0
  gain: 1.295726760910927
objects:
- id: o0
  type: spoon
  at:
  - 0.7098972522922649
  - -0.2271770229418103
  yaw_deg: -6.906138835457956
  pictogram: null
- id: o1
  type: mug-blue
  at:
  - 0.3359657040189418
  - -0.43519058176849246
  yaw_deg: 21.571460491769095
  pictogram:
    task: pick
    size: 0.05539344526702964
    facing_deg: 171.77527538261367
    height: null
    tilt_deg: 16.601289180412277
- id: o2
  type: spoon
  at:
  - 0.9063947463220714
  - -0.13511663989241482
  yaw_deg: -22.092790612519284
  pictogram:
    task: pick
    size: 0.05594399508204226
    facing_deg: 187.03043877807255
    height: null
    tilt_deg: 15.476273990653349
- id: o3
  type: fork
  at:
  - 0.8136927185620793
  - 0.39805709039969006
  yaw_deg: 7.426767237291479
  pictogram:
    task: place
    size: 0.06388106748310565
    facing_deg: 168.88704796258722
    height: null
    tilt_deg: 0.1992086473574295
- id: o4
  type: cup-red
  at:
  - 0.7647469174066526
  - 0.17954592384975437
  yaw_deg: -25.224849490909396
  pictogram: null
- id: o5
  type: bottle-water
  at:
  - 0.8546650841920821
  - -0.42667321321093443
  yaw_deg: -26.173542993848088
  pictogram:
    task: hand-over
    size: 0.05429202892072268
    facing_deg: 183.01180422926856
    height: null
    tilt_deg: 9.406123439724716
- id: o6
  type: lamp
  at:
  - 0.3267741222967669
  - 0.040425778955269824
  yaw_deg: 1.1506929870041063
  pictogram:
    task: switch-light
    size: 0.05303355073149628
    facing_deg: 195.1375928272149
    height: null
    tilt_deg: 12.151841360207346
- id: o7
  type: plate
  at:
  - 0.5868931214107085
  - 0.2699153447932102
  yaw_deg: 22.355054764459766
  pictogram:
    task: place
    size: 0.06471678440528508
    facing_deg: 191.1261313266723
    height: null
    tilt_deg: 9.664937598996733
