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
      - 118
      - 142
      - 243
      accent:
      - 69
      - 214
      - 84
      text: null
      seed: 13566791208456605509
  repeat:
  - 8.131479237114357
  - 11.745470009165183
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 233
      - 177
      - 60
      accent:
      - 36
      - 111
      - 195
      text: null
      seed: 3113957322318567515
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
  ambient: 0.5524465051798242
  diffuse: 0.44537316354594014
  direction:
  - -0.07239454316590965
  - -0.4909263471662513
  - -1.0
  gain: 0.7472251677637426
objects:
- id: o0
  type: lamp
  at:
  - 0.43985730127826883
  - 0.09827051268465761
  yaw_deg: -6.123722944936073
  pictogram:
    task: switch-light
    size: 0.05298909567820994
    facing_deg: 212.99959647423225
    height: null
    tilt_deg: 18.155725310542635
- id: o1
  type: plate
  at:
  - 0.8520496723476754
  - -0.09413494379972245
  yaw_deg: 29.282132732703225
  pictogram:
    task: pick
    size: 0.053122665201171274
    facing_deg: 151.97973669493388
    height: null
    tilt_deg: 5.715016991726465
- id: o2
  type: apple
  at:
  - 0.3668001580243972
  - -0.36064020144772446
  yaw_deg: 0.0892219929523499
  pictogram: null
