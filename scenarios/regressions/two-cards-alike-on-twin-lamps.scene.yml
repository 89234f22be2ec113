table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:aero1.jpg
      crop: null
  repeat:
  - 3.446921209916738
  - 4.978886192101955
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:fruits.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 110
      - 183
      - 92
      accent:
      - 135
      - 230
      - 152
      text: null
      seed: 758608585739326683
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:coffee.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4226267456156047
  diffuse: 0.6788991420343327
  direction:
  - -0.2298390159142517
  - -0.36685344188695945
  - -1.0
  gain: 0.6420082294988835
objects:
- id: o0
  type: lamp
  at:
  - 0.6019470868139332
  - 0.13103441640848681
  yaw_deg: -14.65260738699146
  pictogram:
    task: switch-light
    size: 0.042518302192621094
    facing_deg: 175.17047400768885
    height: null
    tilt_deg: 12.777804073641983
- id: o1
  type: book
  at:
  - 0.8969176351608621
  - -0.05745167786767796
  yaw_deg: -24.95794090449969
  pictogram:
    task: place
    size: 0.052605691717796804
    facing_deg: 172.4198054474545
    height: null
    tilt_deg: 17.60466965184028
- id: o2
  type: fork
  at:
  - 0.8402583076201655
  - -0.41527781129106267
  yaw_deg: 3.87546893379308
  pictogram:
    task: place
    size: 0.06187157909543517
    facing_deg: 154.20080910577798
    height: null
    tilt_deg: 4.740253013286195
- id: o3
  type: hairbrush
  at:
  - 0.6361622451473746
  - -0.21049442135034463
  yaw_deg: -15.385184517755427
  pictogram: null
- id: o4
  type: lamp
  at:
  - 0.8992823368663969
  - 0.32171690969802447
  yaw_deg: -5.736522164580251
  pictogram:
    task: switch-light
    size: 0.0429696729360627
    facing_deg: 199.2406551377626
    height: null
    tilt_deg: 9.484115121497547
- id: o5
  type: mug-blue
  at:
  - 0.4311008677987662
  - 0.3836338324676291
  yaw_deg: -14.154614613778538
  pictogram:
    task: hand-over
    size: 0.041407944805439106
    facing_deg: 164.25513099063056
    height: null
    tilt_deg: 4.409655561558812
