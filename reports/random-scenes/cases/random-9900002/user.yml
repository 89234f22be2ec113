table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 6.372176674068372
  - 9.204255195876536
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
      kind: wood
      base:
      - 68
      - 186
      - 137
      accent:
      - 201
      - 51
      - 133
      text: null
      seed: 4469206995038762539
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.39419016795787093
  diffuse: 0.33833898150384856
  direction:
  - -0.6595545238038203
  - -0.3929118508114524
  - -1.0
  gain: 0.8176111269528209
objects:
- id: o0
  type: book
  at:
  - 0.42002068662673175
  - 0.285758777717856
  yaw_deg: 15.030353882647638
  pictogram:
    task: pick
    size: 0.05367788433006594
    facing_deg: 211.36867963249802
    height: null
    tilt_deg: 5.714922792968249
- id: o1
  type: spoon
  at:
  - 0.7217203876813585
  - -0.25535749397979524
  yaw_deg: 8.098721978948426
  pictogram:
    task: pick
    size: 0.06215030115827213
    facing_deg: 187.5525779646578
    height: null
    tilt_deg: 13.23145944800725
- id: o2
  type: cup-red
  at:
  - 0.7400795587591491
  - 0.058825840320963524
  yaw_deg: 3.9388770972217273
  pictogram:
    task: pick
    size: 0.05501735591698235
    facing_deg: 150.38985577934693
    height: null
    tilt_deg: 2.1611780961338622
- id: o3
  type: apple
  at:
  - 0.5824826833621759
  - 0.34111713177381653
  yaw_deg: -9.0927231491101
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.39496608763671787
  - 0.07806392552093416
  yaw_deg: -28.360496565979275
  pictogram:
    task: hand-over
    size: 0.04191360936638481
    facing_deg: 157.9111852084659
    height: null
    tilt_deg: 6.858256193735457
- id: o5
  type: bottle-juice
  at:
  - 0.7517010613498026
  - 0.22388629847292807
  yaw_deg: -16.874954944484173
  pictogram: null
- id: o6
  type: plate
  at:
  - 0.38441174175134274
  - -0.14404770379637608
  yaw_deg: 20.93520234204683
  pictogram:
    task: eat
    size: 0.06966254292234761
    facing_deg: 207.05579975225072
    height: null
    tilt_deg: 0.6140527176946886
- id: o7
  type: cup-red
  at:
  - 0.8302968931759804
  - 0.44079824824670805
  yaw_deg: 20.401569518494895
  pictogram:
    task: place
    size: 0.050431460865904415
    facing_deg: 158.94157900961457
    height: null
    tilt_deg: 16.464461677955708
