table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 249
      - 143
      - 212
      accent:
      - 42
      - 46
      - 117
      text: null
      seed: 10599470592745303944
  repeat:
  - 5.698561011498011
  - 8.231254794386016
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 230
      - 237
      - 28
      accent:
      - 96
      - 172
      - 182
      text: null
      seed: 10687617666116113681
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5560313194312831
  diffuse: 0.7567799838003267
  direction:
  - 0.3160575191467001
  - -0.09949800699388445
  - -1.0
  gain: 0.7281123816870394
objects:
- id: o0
  type: bottle-water
  at:
  - 0.5059896684422419
  - 0.007364607606166463
  yaw_deg: 22.50782332272007
  pictogram:
    task: scratch
    size: 0.044786180245285266
    facing_deg: 199.3961368866228
    height: null
    tilt_deg: 4.6307966214510365
- id: o1
  type: lamp
  at:
  - 0.5072201855077
  - 0.2872995349675067
  yaw_deg: -0.8662899059607554
  pictogram:
    task: pick
    size: 0.045480619912276324
    facing_deg: 186.05927063035432
    height: null
    tilt_deg: 18.627942013579222
- id: o2
  type: spoon
  at:
  - 0.7379267228337841
  - 0.44088491436842026
  yaw_deg: -22.123705819032494
  pictogram:
    task: hand-over
    size: 0.048327495590688954
    facing_deg: 196.50021801607124
    height: null
    tilt_deg: 16.165857085734316
- id: o3
  type: mug-blue
  at:
  - 0.34017664615735815
  - 0.212372169433384
  yaw_deg: 9.698221137140408
  pictogram:
    task: eat
    size: 0.05845761423825148
    facing_deg: 205.7447020238155
    height: null
    tilt_deg: 12.79143957627383
