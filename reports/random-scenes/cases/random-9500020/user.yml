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
      - 112
      - 230
      - 204
      accent:
      - 130
      - 113
      - 85
      text: null
      seed: 1358965338715700752
  repeat:
  - 4.669926188708201
  - 6.745448939245179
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
      - 158
      - 89
      - 105
      accent:
      - 68
      - 99
      - 210
      text: null
      seed: 12072617205394228789
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3549393576488676
  diffuse: 0.6617406777149341
  direction:
  - 0.47198062236289196
  - -0.49252892582162994
  - -1.0
  gain: 1.2795808773691233
objects:
- id: o0
  type: cup-red
  at:
  - 0.5005711820744605
  - -0.38435829508988406
  yaw_deg: 24.255115127350663
  pictogram:
    task: hand-over
    size: 0.0606445288245183
    facing_deg: 172.45207180418063
    height: null
    tilt_deg: 8.38943165717906
- id: o1
  type: tea-box
  at:
  - 0.47796124291859515
  - -0.19145544926043448
  yaw_deg: -24.57310293267732
  pictogram:
    task: place
    size: 0.05216864844074885
    facing_deg: 175.2365593987132
    height: null
    tilt_deg: 12.023310401749129
- id: o2
  type: mug-white
  at:
  - 0.4649485786599994
  - 0.17094206322703212
  yaw_deg: 17.391521515772617
  pictogram:
    task: pick
    size: 0.05667900931912631
    facing_deg: 159.56054514232275
    height: null
    tilt_deg: 10.030027641700542
- id: o3
  type: lamp
  at:
  - 0.9121694252102956
  - -0.12914348021719926
  yaw_deg: 6.010377167296426
  pictogram:
    task: switch-light
    size: 0.059524323742501675
    facing_deg: 155.37516961990167
    height: null
    tilt_deg: 0.0636102125114002
