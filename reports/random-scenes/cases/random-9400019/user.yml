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
      - 193
      - 65
      - 181
      accent:
      - 149
      - 129
      - 232
      text: null
      seed: 17155887936921140383
  repeat:
  - 4.3800625873532475
  - 6.326757070621357
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 204
      - 233
      - 148
      accent:
      - 181
      - 93
      - 199
      text: null
      seed: 11443912921161488035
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
  ambient: 0.534785670901919
  diffuse: 0.6841177352515172
  direction:
  - 0.15566450352858996
  - 0.4324770564139133
  - -1.0
  gain: 0.8144853649407585
objects:
- id: o0
  type: bottle-water
  at:
  - 0.8313930284197684
  - 0.11402887800324635
  yaw_deg: -21.4861973419403
  pictogram: null
- id: o1
  type: book
  at:
  - 0.5983206849443424
  - -0.3514850536549287
  yaw_deg: -4.709853901507429
  pictogram:
    task: hand-over
    size: 0.040521679907583354
    facing_deg: 147.69808280054684
    height: null
    tilt_deg: 3.698561562736713
- id: o2
  type: tea-box
  at:
  - 0.8185037337260995
  - -0.09585182024873884
  yaw_deg: 3.462192816941034
  pictogram:
    task: place
    size: 0.053927979757202704
    facing_deg: 192.79322735422517
    height: null
    tilt_deg: 12.926524380306024
- id: o3
  type: lamp
  at:
  - 0.733318140589768
  - 0.4002337775613114
  yaw_deg: 23.150487822872734
  pictogram:
    task: switch-light
    size: 0.06287930688806348
    facing_deg: 196.16152809596696
    height: null
    tilt_deg: 4.438541469106565
- id: o4
  type: cup-red
  at:
  - 0.35278084064136084
  - -0.06608085814826584
  yaw_deg: -1.6817675612813971
  pictogram:
    task: place
    size: 0.05629446835940635
    facing_deg: 212.55321037434186
    height: null
    tilt_deg: 14.02712596702374
- id: o5
  type: spoon
  at:
  - 0.8558281966905305
  - 0.28921872319398656
  yaw_deg: 28.66604073845364
  pictogram:
    task: place
    size: 0.04704061519183856
    facing_deg: 210.70690422484165
    height: null
    tilt_deg: 11.493176251651462
- id: o6
  type: lamp
  at:
  - 0.5730177708347828
  - 0.18626933661943107
  yaw_deg: 28.081226424693426
  pictogram:
    task: switch-light
    size: 0.06602072011332133
    facing_deg: 169.03527625786523
    height: null
    tilt_deg: 13.344861860192774
- id: o7
  type: hairbrush
  at:
  - 0.45368830034530405
  - 0.4108897689060218
  yaw_deg: 10.760636710780751
  pictogram:
    task: scratch
    size: 0.04870882451490941
    facing_deg: 188.68714952121428
    height: null
    tilt_deg: 3.7725079784889948
