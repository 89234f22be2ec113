table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 9.108742605982325
  - 13.15707265308558
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 224
      - 164
      - 197
      accent:
      - 91
      - 95
      - 125
      text: null
      seed: 1483052637797467864
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 106
      - 235
      - 220
      accent:
      - 89
      - 226
      - 210
      text: null
      seed: 3380699160815322588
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
  ambient: 0.47906008124311616
  diffuse: 0.7680734372596805
  direction:
  - -0.5493296645724477
  - 0.5918774962272288
  - -1.0
  gain: 0.7635899731684648
objects:
- id: o0
  type: lamp
  at:
  - 0.7117573830199831
  - -0.3483436242579234
  yaw_deg: -16.781316347698475
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.6229377070375578
  - 0.33926039481676895
  yaw_deg: -17.761104000118525
  pictogram:
    task: pick
    size: 0.06813056609730428
    facing_deg: 196.38868757265328
    height: null
    tilt_deg: 18.57481838957447
- id: o2
  type: plate
  at:
  - 0.448688725193768
  - 0.028216065823576476
  yaw_deg: -29.173415727641437
  pictogram: null
- id: o3
  type: mug-white
  at:
  - 0.8070196185846495
  - 0.40507341734706553
  yaw_deg: 27.57884508776518
  pictogram:
    task: place
    size: 0.054087697366183074
    facing_deg: 148.92464355341298
    height: null
    tilt_deg: 16.54969874276683
- id: o4
  type: lamp
  at:
  - 0.5281470220456977
  - -0.2427344046517162
  yaw_deg: -21.84314399895348
  pictogram:
    task: switch-light
    size: 0.061221148161210284
    facing_deg: 165.09679201560834
    height: null
    tilt_deg: 6.216343857937168
- id: o5
  type: cup-red
  at:
  - 0.3520945846364821
  - -0.33909359128439337
  yaw_deg: 13.527376008853224
  pictogram:
    task: hand-over
    size: 0.056289270250903786
    facing_deg: 203.9369747235757
    height: null
    tilt_deg: 11.396403910656563
- id: o6
  type: apple
  at:
  - 0.7561405534519186
  - -0.13199810265684528
  yaw_deg: 14.71042716429104
  pictogram: null
- id: o7
  type: bottle-juice
  at:
  - 0.8647686424698204
  - 0.11689339912073003
  yaw_deg: 26.957858155308116
  pictogram:
    task: pick
    size: 0.056954624115881494
    facing_deg: 178.41523557903773
    height: null
    tilt_deg: 12.965554406918983
