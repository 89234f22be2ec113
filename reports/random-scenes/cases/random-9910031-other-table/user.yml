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
      - 170
      - 126
      - 89
      accent:
      - 29
      - 129
      - 142
      text: null
      seed: 11049290474761772722
  repeat:
  - 4.673107113529779
  - 6.750043608431904
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 88
      - 48
      - 59
      accent:
      - 97
      - 136
      - 200
      text: null
      seed: 6344253102926591573
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 166
      - 37
      - 99
      accent:
      - 25
      - 203
      - 153
      text: null
      seed: 5396516578596074766
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5164085382364365
  diffuse: 0.3737749613463341
  direction:
  - 0.04825255382154692
  - -0.2263128335802097
  - -1.0
  gain: 0.5533231345140448
objects:
- id: o0
  type: bottle-water
  at:
  - 0.6045701001627196
  - 0.03824042354575363
  yaw_deg: 16.802792847493286
  pictogram:
    task: place
    size: 0.06250701890515413
    facing_deg: 193.29111411259908
    height: null
    tilt_deg: 3.9257296076761783
- id: o1
  type: hairbrush
  at:
  - 0.9150491500788323
  - 0.3102375171385662
  yaw_deg: -12.81491621253479
  pictogram:
    task: scratch
    size: 0.06342861639226852
    facing_deg: 175.3986806768195
    height: null
    tilt_deg: 8.10387146017812
- id: o2
  type: lamp
  at:
  - 0.3267675496537047
  - -0.13268382716509192
  yaw_deg: -23.888832122197847
  pictogram:
    task: switch-light
    size: 0.050996084998825575
    facing_deg: 189.96143172059794
    height: null
    tilt_deg: 6.682128407422683
