table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 8.399298991053195
  - 12.132320764854615
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 136
      - 38
      - 139
      accent:
      - 37
      - 236
      - 162
      text: null
      seed: 17684279499029460894
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 248
      - 158
      - 114
      accent:
      - 60
      - 60
      - 234
      text: null
      seed: 2941176781679872078
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.28548023590153937
  diffuse: 0.5810876077114422
  direction:
  - 0.39070022859725606
  - -0.7681607856585111
  - -1.0
  gain: 1.1984974327616045
objects:
- id: o0
  type: book
  at:
  - 0.9090480771733582
  - 0.07656104755407789
  yaw_deg: 10.671772568894596
  pictogram:
    task: place
    size: 0.04581545138548314
    facing_deg: 208.58319045574146
    height: null
    tilt_deg: 1.4597239864808875
- id: o1
  type: plate
  at:
  - 0.42642014921597926
  - -0.10792626948298252
  yaw_deg: 1.824995080806847
  pictogram:
    task: eat
    size: 0.048122889898548384
    facing_deg: 179.621247708112
    height: null
    tilt_deg: 13.366853583734851
- id: o2
  type: book
  at:
  - 0.5769825864415243
  - 0.25280102783668834
  yaw_deg: -23.28317174084404
  pictogram:
    task: hand-over
    size: 0.056391795950219634
    facing_deg: 198.8090649813638
    height: null
    tilt_deg: 11.533526278837662
- id: o3
  type: spoon
  at:
  - 0.9096926731218287
  - 0.4341317656326858
  yaw_deg: 14.10217090786115
  pictogram:
    task: place
    size: 0.06954005042301085
    facing_deg: 167.0499037677663
    height: null
    tilt_deg: 13.367646385417888
- id: o4
  type: mug-white
  at:
  - 0.6761951682803026
  - -0.11618966732444132
  yaw_deg: 15.572656361567198
  pictogram:
    task: place
    size: 0.04101990552923274
    facing_deg: 210.89960347354838
    height: null
    tilt_deg: 4.93532771955659
