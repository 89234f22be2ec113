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
      - 81
      - 81
      - 48
      accent:
      - 111
      - 244
      - 127
      text: null
      seed: 5734931623552963582
  repeat:
  - 7.228122500125114
  - 10.440621389069609
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 190
      - 121
      - 107
      accent:
      - 66
      - 150
      - 93
      text: null
      seed: 18137388334757488872
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 130
      - 86
      - 150
      accent:
      - 186
      - 108
      - 189
      text: null
      seed: 1898506618930845005
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.49646770878523644
  diffuse: 0.41081115994994716
  direction:
  - -0.005990217555867261
  - -0.14455766031068895
  - -1.0
  gain: 0.8795607923149052
objects:
- id: o0
  type: spoon
  at:
  - 0.5878740304865602
  - 0.40624366329714584
  yaw_deg: 19.187526222068307
  pictogram:
    task: eat
    size: 0.04095143163307882
    facing_deg: 153.99053081055413
    height: null
    tilt_deg: 18.255123477099726
- id: o1
  type: lamp
  at:
  - 0.49229412114593707
  - -0.19392637607165888
  yaw_deg: 10.408837864536125
  pictogram:
    task: switch-light
    size: 0.05043663650093411
    facing_deg: 199.9276395134757
    height: null
    tilt_deg: 7.472004401676147
- id: o2
  type: tea-box
  at:
  - 0.5309384994093472
  - -0.01541894624989455
  yaw_deg: 16.009036616716024
  pictogram: null
