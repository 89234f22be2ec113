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
  - 7.65548128328428
  - 11.057917409188404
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
      kind: checks
      base:
      - 46
      - 166
      - 138
      accent:
      - 222
      - 89
      - 29
      text: null
      seed: 13083878587266493916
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
  ambient: 0.3297901838150218
  diffuse: 0.33470801617924945
  direction:
  - 0.43947306535242503
  - -0.5804887494490849
  - -1.0
  gain: 0.8142115248723862
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.3567166136662394
  - -0.010573370606235333
  yaw_deg: 13.472130720306616
  pictogram:
    task: place
    size: 0.06406464721906936
    facing_deg: 199.10589778646377
    height: null
    tilt_deg: 8.995959850555373
- id: o1
  type: apple
  at:
  - 0.7990613605108137
  - -0.4139809098008014
  yaw_deg: 24.845106167854098
  pictogram: null
- id: o2
  type: spoon
  at:
  - 0.820614092000017
  - -0.16968242299632405
  yaw_deg: -4.407735289266327
  pictogram:
    task: place
    size: 0.06215595160045485
    facing_deg: 189.13206669172243
    height: null
    tilt_deg: 3.4860605971244274
