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
  - 9.777504133695636
  - 14.123061526449252
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 107
      - 170
      - 191
      accent:
      - 47
      - 190
      - 200
      text: null
      seed: 4832294345198508607
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 221
      - 228
      - 54
      accent:
      - 103
      - 105
      - 172
      text: null
      seed: 10096713525092012134
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6265830275297063
  diffuse: 0.4154880651245222
  direction:
  - -0.7604259888375137
  - -0.6897994614772739
  - -1.0
  gain: 1.4884503614547295
objects:
- id: o0
  type: lamp
  at:
  - 0.4931540448366687
  - -0.11943461328790979
  yaw_deg: -6.568181863373852
  pictogram:
    task: switch-light
    size: 0.04605094023011776
    facing_deg: 201.24952453363085
    height: null
    tilt_deg: 19.87244585848549
- id: o1
  type: plate
  at:
  - 0.3867806029378199
  - 0.2093570144049137
  yaw_deg: -24.894261114390765
  pictogram:
    task: place
    size: 0.054745667468713184
    facing_deg: 205.39970877942702
    height: null
    tilt_deg: 11.239309978513962
- id: o2
  type: mug-white
  at:
  - 0.6447861131557909
  - -0.42584966367059174
  yaw_deg: 24.736271473530714
  pictogram:
    task: place
    size: 0.04903906964218908
    facing_deg: 174.4544351173548
    height: null
    tilt_deg: 3.4295579935747167
- id: o3
  type: lamp
  at:
  - 0.8472931917155371
  - 0.28084300243883
  yaw_deg: -4.53400321906085
  pictogram:
    task: switch-light
    size: 0.06679341909402528
    facing_deg: 158.4589103622559
    height: null
    tilt_deg: 11.235250920513643
