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
      - 25
      - 244
      - 38
      accent:
      - 93
      - 35
      - 205
      text: null
      seed: 10091175800058570600
  repeat:
  - 5.803564708550994
  - 8.382926801240323
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 35
      - 129
      - 129
      accent:
      - 220
      - 189
      - 209
      text: null
      seed: 8892965636844703742
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6802581210306125
  diffuse: 0.3595766946312727
  direction:
  - -0.10506197320120947
  - 0.7045479559463832
  - -1.0
  gain: 1.1889795583682314
objects:
- id: o0
  type: spoon
  at:
  - 0.5594765854502418
  - -0.17266500006964225
  yaw_deg: -7.861991233699754
  pictogram:
    task: place
    size: 0.04197687999616844
    facing_deg: 192.65793274022818
    height: null
    tilt_deg: 17.090739276832984
- id: o1
  type: lamp
  at:
  - 0.8496614688471518
  - 0.2906657877743887
  yaw_deg: 17.44914674813539
  pictogram: null
- id: o2
  type: hairbrush
  at:
  - 0.4425005104702925
  - 0.009351495830246392
  yaw_deg: -15.071546934134421
  pictogram:
    task: place
    size: 0.04685878339554806
    facing_deg: 210.38637994947368
    height: null
    tilt_deg: 3.053243015139846
- id: o3
  type: lamp
  at:
  - 0.7821452427515594
  - -0.06710816838238097
  yaw_deg: -29.332784086460126
  pictogram:
    task: switch-light
    size: 0.06330957367808386
    facing_deg: 193.3070984955183
    height: null
    tilt_deg: 2.1704685418775815
