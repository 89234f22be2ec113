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
      - 125
      - 143
      - 201
      accent:
      - 219
      - 74
      - 61
      text: null
      seed: 17082630470314524724
  repeat:
  - 7.556219309192361
  - 10.914539002166745
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 209
      - 124
      - 136
      accent:
      - 57
      - 185
      - 222
      text: null
      seed: 10609009723692103297
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.572236194662643
  diffuse: 0.3520963895763075
  direction:
  - 0.5474115132929549
  - 0.7502899226247113
  - -1.0
  gain: 0.8576586645712575
objects:
- id: o0
  type: mug-blue
  at:
  - 0.514475153451894
  - -0.16403363087180856
  yaw_deg: -2.071061412924273
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.8992579837481915
  - 0.19845568572874406
  yaw_deg: 1.1481532600532134
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.757657063152625
  - 0.316254830672259
  yaw_deg: -19.977845635228768
  pictogram:
    task: place
    size: 0.0626146577529892
    facing_deg: 206.3827060895434
    height: null
    tilt_deg: 0.5802003285480328
- id: o3
  type: apple
  at:
  - 0.4511087759348309
  - 0.28609380820742464
  yaw_deg: 28.499633293427927
  pictogram: null
- id: o4
  type: spoon
  at:
  - 0.7489064581396236
  - -0.33052076530749336
  yaw_deg: 29.647850239259164
  pictogram:
    task: eat
    size: 0.0453995990184011
    facing_deg: 157.96251009540273
    height: null
    tilt_deg: 19.27750933730987
- id: o5
  type: apple
  at:
  - 0.583293400363071
  - -0.4118997501615866
  yaw_deg: -0.06092055439610533
  pictogram: null
- id: o6
  type: fork
  at:
  - 0.40522411514843415
  - -0.045987040729481614
  yaw_deg: -5.55885020693648
  pictogram:
    task: place
    size: 0.059516731455382256
    facing_deg: 150.9258510089651
    height: null
    tilt_deg: 9.241147100609002
