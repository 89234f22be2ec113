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
      - 136
      - 121
      - 118
      accent:
      - 248
      - 92
      - 54
      text: null
      seed: 6309831449221245460
  repeat:
  - 6.524212042838155
  - 9.423861839655112
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 62
      - 195
      - 35
      accent:
      - 130
      - 23
      - 80
      text: null
      seed: 3267303018788150470
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.46839701147176116
  diffuse: 0.9008253519955572
  direction:
  - -0.6832337636025045
  - -0.1328125266076977
  - -1.0
  gain: 1.080103958888203
objects:
- id: o0
  type: mug-white
  at:
  - 0.8168918999697665
  - 0.40758597671132346
  yaw_deg: -7.56091273937329
  pictogram:
    task: pick
    size: 0.04360970392887588
    facing_deg: 214.89895363332647
    height: null
    tilt_deg: 12.11882720578636
- id: o1
  type: cup-red
  at:
  - 0.48228414015429233
  - 0.45057015215632373
  yaw_deg: -15.135405606825998
  pictogram: null
- id: o2
  type: cup-red
  at:
  - 0.555077686224446
  - 0.19837175920067518
  yaw_deg: -1.7339926049893641
  pictogram:
    task: place
    size: 0.06654693840610296
    facing_deg: 204.28637891272817
    height: null
    tilt_deg: 13.897111255886907
- id: o3
  type: cup-red
  at:
  - 0.4136854578283574
  - -0.004848420633139306
  yaw_deg: -4.620204331347733
  pictogram:
    task: hand-over
    size: 0.06295724833300048
    facing_deg: 178.67958541645982
    height: null
    tilt_deg: 12.693170264169424
