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
      - 192
      - 205
      - 177
      accent:
      - 110
      - 156
      - 197
      text: null
      seed: 10829108084920650490
  repeat:
  - 2.485206713090438
  - 3.5897430300195214
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 56
      - 137
      - 141
      accent:
      - 154
      - 114
      - 23
      text: null
      seed: 14255518618437165945
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 25
      - 143
      - 197
      accent:
      - 217
      - 223
      - 82
      text: null
      seed: 13695094665729181199
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4351452954739797
  diffuse: 0.7743549424483661
  direction:
  - -0.20598570611255418
  - -0.05515986923208871
  - -1.0
  gain: 1.111745940845226
objects:
- id: o0
  type: bottle-water
  at:
  - 0.5238583532888103
  - 0.03209801507253847
  yaw_deg: -9.622582504226258
  pictogram:
    task: brush
    size: 0.0629964233521408
    facing_deg: 173.98858786437117
    height: null
    tilt_deg: 9.16601298852989
- id: o1
  type: bottle-water
  at:
  - 0.7573319899295666
  - -0.28874684135733236
  yaw_deg: 15.816193734381713
  pictogram: null
- id: o2
  type: spoon
  at:
  - 0.8874493416829935
  - -0.13586107046794238
  yaw_deg: 26.601689809772367
  pictogram:
    task: pick
    size: 0.04572040798836707
    facing_deg: 167.46739335197802
    height: null
    tilt_deg: 3.277448532547349
- id: o3
  type: spoon
  at:
  - 0.8098505282425781
  - 0.4248569821536483
  yaw_deg: -25.43257728996524
  pictogram:
    task: hand-over
    size: 0.06091247255638167
    facing_deg: 179.63222505376115
    height: null
    tilt_deg: 17.570490468025337
