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
      - 79
      - 112
      - 165
      accent:
      - 136
      - 132
      - 150
      text: null
      seed: 17100629774652774445
  repeat:
  - 7.271279678680521
  - 10.502959535871865
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 30
      - 239
      - 167
      accent:
      - 71
      - 221
      - 66
      text: null
      seed: 4164452601407868880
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
  ambient: 0.41928573610778314
  diffuse: 0.546377774545062
  direction:
  - 0.07163533131522537
  - 0.6680353553463789
  - -1.0
  gain: 0.7026010498295578
objects:
- id: o0
  type: bottle-water
  at:
  - 0.7687134923782446
  - -0.16868376199118162
  yaw_deg: 10.53482473037812
  pictogram:
    task: pick
    size: 0.06180735750171804
    facing_deg: 178.58520830840442
    height: null
    tilt_deg: 9.609023958112296
- id: o1
  type: spoon
  at:
  - 0.7597543177054751
  - 0.3793514672344097
  yaw_deg: -13.58433370641595
  pictogram: null
- id: o2
  type: cup-red
  at:
  - 0.48232347766677175
  - 0.11762812616051815
  yaw_deg: 26.626876881854315
  pictogram:
    task: hand-over
    size: 0.06973039038714651
    facing_deg: 167.17497403036657
    height: null
    tilt_deg: 14.69351618857245
- id: o3
  type: cup-red
  at:
  - 0.5080823387403622
  - -0.11662013641933232
  yaw_deg: 21.32349265945365
  pictogram: null
- id: o4
  type: plate
  at:
  - 0.34131760185353766
  - 0.22703268370795657
  yaw_deg: 17.55869375060611
  pictogram: null
