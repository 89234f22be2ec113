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
      - 37
      - 41
      - 248
      accent:
      - 246
      - 60
      - 75
      text: null
      seed: 4297006015089888819
  repeat:
  - 5.762090114535075
  - 8.323019054328443
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 116
      - 180
      - 156
      accent:
      - 103
      - 175
      - 137
      text: null
      seed: 6518594046843503783
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 186
      - 148
      - 64
      accent:
      - 101
      - 207
      - 144
      text: null
      seed: 14652391111865501726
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
  ambient: 0.5435457947219877
  diffuse: 0.6710350573260461
  direction:
  - -0.26174550388951345
  - 0.368244017419898
  - -1.0
  gain: 0.7165783829093592
objects:
- id: o0
  type: tea-box
  at:
  - 0.3662948867502416
  - -0.41155227922021115
  yaw_deg: 6.839476078396558
  pictogram:
    task: place
    size: 0.04700337935511236
    facing_deg: 168.11958232880676
    height: null
    tilt_deg: 16.497238745018983
- id: o1
  type: tea-box
  at:
  - 0.4705188152684552
  - -0.04487429079965502
  yaw_deg: 12.70369977527681
  pictogram:
    task: pick
    size: 0.0549478612971457
    facing_deg: 170.26312527171532
    height: null
    tilt_deg: 13.218482376813485
- id: o2
  type: mug-blue
  at:
  - 0.3420292156437518
  - 0.2204295164169616
  yaw_deg: -7.200152670758563
  pictogram:
    task: drink
    size: 0.05408401434837012
    facing_deg: 184.7755045982989
    height: null
    tilt_deg: 15.249027981683758
