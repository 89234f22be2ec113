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
      - 78
      - 163
      - 116
      accent:
      - 51
      - 227
      - 119
      text: null
      seed: 16532259313021003347
  repeat:
  - 4.533999629564651
  - 6.549110576037829
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 230
      - 147
      - 71
      accent:
      - 241
      - 121
      - 226
      text: null
      seed: 11259706721816077934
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
  ambient: 0.5267722111501059
  diffuse: 0.3422422325532618
  direction:
  - -0.4923457982591611
  - 0.6504283939705968
  - -1.0
  gain: 0.6560418455227129
objects:
- id: o0
  type: spoon
  at:
  - 0.6794801808438098
  - 0.25026680316635713
  yaw_deg: -14.697535927659997
  pictogram:
    task: pick
    size: 0.05274200609441118
    facing_deg: 179.2311629880144
    height: null
    tilt_deg: 8.271863322306352
- id: o1
  type: mug-blue
  at:
  - 0.35898817210932704
  - -0.021758035990514114
  yaw_deg: -0.26684511755969
  pictogram:
    task: pick
    size: 0.04484741973780808
    facing_deg: 174.9751833910544
    height: null
    tilt_deg: 6.794417060302149
- id: o2
  type: lamp
  at:
  - 0.4265395789563474
  - -0.438616857673926
  yaw_deg: 21.32556028946633
  pictogram:
    task: switch-light
    size: 0.04185708225965553
    facing_deg: 207.91219215868168
    height: null
    tilt_deg: 16.237482353974464
- id: o3
  type: plate
  at:
  - 0.4931170850523583
  - -0.2510720521203125
  yaw_deg: 0.8764242158181226
  pictogram:
    task: eat
    size: 0.040084355555198015
    facing_deg: 167.6039855079075
    height: null
    tilt_deg: 16.324861328674874
- id: o4
  type: spoon
  at:
  - 0.7857495941743802
  - -0.29970639312534514
  yaw_deg: 11.745449962403782
  pictogram:
    task: place
    size: 0.047065528338319784
    facing_deg: 167.08946677337366
    height: null
    tilt_deg: 15.537737885593241
- id: o5
  type: lamp
  at:
  - 0.4777063104223733
  - 0.2644269657464515
  yaw_deg: -13.482398885551422
  pictogram: null
