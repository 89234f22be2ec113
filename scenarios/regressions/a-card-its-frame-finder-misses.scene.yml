# The table of seed 9100013 (scene::random_case), as generated.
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
      - 54
      - 247
      - 125
      accent:
      - 134
      - 151
      - 91
      text: null
      seed: 493405193109959173
  repeat:
  - 2.45803652120318
  - 3.5504971972934825
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 89
      - 66
      - 98
      accent:
      - 52
      - 24
      - 22
      text: null
      seed: 14318479624875422143
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 113
      - 175
      - 54
      accent:
      - 57
      - 28
      - 105
      text: null
      seed: 12240558287070526089
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:coffee.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.430191121450722
  diffuse: 0.8356082335679464
  direction:
  - -0.5091665531488059
  - 0.12808516605601317
  - -1.0
  gain: 0.8820974697137741
objects:
- id: o0
  type: mug-white
  at:
  - 0.7505212958295244
  - -0.35013851798728485
  yaw_deg: 17.228489944754898
  pictogram:
    task: pick
    size: 0.06661887025742269
    facing_deg: 174.52850962120166
    height: null
    tilt_deg: 9.433958350908881
- id: o1
  type: mug-white
  at:
  - 0.492881555840209
  - 0.3917099539661532
  yaw_deg: -23.091508512041763
  pictogram:
    task: drink
    size: 0.06944186923191019
    facing_deg: 177.3428377365709
    height: null
    tilt_deg: 17.60905588262096
- id: o2
  type: fork
  at:
  - 0.43273115159542913
  - 0.1796064968054731
  yaw_deg: -11.305031525106031
  pictogram:
    task: pick
    size: 0.04988939486711198
    facing_deg: 197.8697703631958
    height: null
    tilt_deg: 0.20319425681757597
