table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 225
      - 158
      - 48
      accent:
      - 208
      - 41
      - 130
      text: null
      seed: 3715474270003718455
  repeat:
  - 8.78323537176512
  - 12.686895536994061
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 69
      - 93
      - 204
      accent:
      - 245
      - 135
      - 179
      text: null
      seed: 2774872988103295254
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 23
      - 223
      - 123
      accent:
      - 79
      - 95
      - 196
      text: null
      seed: 17113014980163597755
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
  ambient: 0.5135014853657506
  diffuse: 0.3525991460891658
  direction:
  - -0.452543034448669
  - -0.1927585941383484
  - -1.0
  gain: 0.7044821300975216
objects:
- id: o0
  type: mug-white
  at:
  - 0.43462680498713824
  - 0.2717188192607286
  yaw_deg: 18.549725887971746
  pictogram:
    task: hand-over
    size: 0.0677039222010769
    facing_deg: 165.3460220093241
    height: null
    tilt_deg: 19.891504003231674
- id: o1
  type: mug-blue
  at:
  - 0.6502119814580488
  - 0.04630481218472911
  yaw_deg: -0.10615933485203399
  pictogram:
    task: hand-over
    size: 0.052249820154858136
    facing_deg: 163.74765034903453
    height: null
    tilt_deg: 10.959601321913244
- id: o2
  type: book
  at:
  - 0.9005844372525227
  - -0.14767501606409628
  yaw_deg: 20.365843309084767
  pictogram:
    task: place
    size: 0.057978326360325724
    facing_deg: 166.76317028760715
    height: null
    tilt_deg: 17.518159400027056
- id: o3
  type: cup-red
  at:
  - 0.5645033403672134
  - -0.2764873130382851
  yaw_deg: 7.019407310283015
  pictogram:
    task: pick
    size: 0.0642181702444329
    facing_deg: 201.46547906784957
    height: null
    tilt_deg: 14.309261053470728
- id: o4
  type: cup-red
  at:
  - 0.7347146965856978
  - 0.385322698528865
  yaw_deg: -9.670519719893107
  pictogram:
    task: pick
    size: 0.04533472010504255
    facing_deg: 191.53802629742773
    height: null
    tilt_deg: 7.795260802250223
