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
  - 7.935671642970858
  - 11.462636817624572
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 235
      - 175
      - 206
      accent:
      - 78
      - 35
      - 161
      text: null
      seed: 13132082885038091230
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 44
      - 27
      - 180
      accent:
      - 100
      - 90
      - 110
      text: null
      seed: 3858414826827450441
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3562664309749143
  diffuse: 0.41793287361870124
  direction:
  - -0.7097491786362711
  - 0.05210773186818507
  - -1.0
  gain: 0.9288349374578947
objects:
- id: o0
  type: tea-box
  at:
  - 0.6752936681968511
  - -0.00907568149696969
  yaw_deg: 5.741252000704613
  pictogram:
    task: place
    size: 0.06772173806190379
    facing_deg: 171.7159537672477
    height: null
    tilt_deg: 11.092409477502446
- id: o1
  type: book
  at:
  - 0.7192610488548989
  - -0.26672060155407284
  yaw_deg: -1.2454858107387068
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.531993337774484
  - 0.21739700621288557
  yaw_deg: 25.182086195965013
  pictogram:
    task: eat
    size: 0.06603820651604472
    facing_deg: 168.14420512611687
    height: null
    tilt_deg: 6.7508938208491776
- id: o3
  type: bottle-juice
  at:
  - 0.4981043086271407
  - -0.16564895863204243
  yaw_deg: -24.09815468226606
  pictogram:
    task: pick
    size: 0.061528036102494146
    facing_deg: 204.02766783864186
    height: null
    tilt_deg: 2.3319787146624105
- id: o4
  type: book
  at:
  - 0.777626155785267
  - 0.3741713781588354
  yaw_deg: -0.5892531495037012
  pictogram:
    task: place
    size: 0.05797208361917614
    facing_deg: 191.4073025966763
    height: null
    tilt_deg: 7.354768560735825
- id: o5
  type: bottle-water
  at:
  - 0.43065210836511963
  - -0.38139410635665394
  yaw_deg: 15.95280610361695
  pictogram: null
- id: o6
  type: fork
  at:
  - 0.33655622077593245
  - 0.11981046355844792
  yaw_deg: 15.33084359661028
  pictogram:
    task: pick
    size: 0.05062198898705322
    facing_deg: 148.63609742390824
    height: null
    tilt_deg: 2.2222302229730495
