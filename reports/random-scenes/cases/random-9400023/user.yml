table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 5.1294378236789075
  - 7.4091879675362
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
      kind: checks
      base:
      - 222
      - 152
      - 241
      accent:
      - 175
      - 200
      - 215
      text: null
      seed: 17723880543631451707
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5132461922870638
  diffuse: 0.6639383223283466
  direction:
  - 0.15499244828390923
  - -0.45755120459972115
  - -1.0
  gain: 1.022943534317796
objects:
- id: o0
  type: fork
  at:
  - 0.37953330730124657
  - -0.1753527419634721
  yaw_deg: 7.046965711558755
  pictogram:
    task: pick
    size: 0.05395797412595134
    facing_deg: 170.94825092279734
    height: null
    tilt_deg: 5.277900191636302
- id: o1
  type: cup-red
  at:
  - 0.42374123770103733
  - -0.3519899662430785
  yaw_deg: -1.2086742754911626
  pictogram:
    task: pick
    size: 0.05891464839658418
    facing_deg: 207.6853878897367
    height: null
    tilt_deg: 3.2662739878915836
- id: o2
  type: book
  at:
  - 0.8371938227265128
  - 0.13775663844830124
  yaw_deg: 15.210231224145197
  pictogram:
    task: place
    size: 0.0559583273459099
    facing_deg: 193.10266740303828
    height: null
    tilt_deg: 17.549536720347167
- id: o3
  type: hairbrush
  at:
  - 0.688692761315754
  - -0.2137898579227518
  yaw_deg: -24.622313985630647
  pictogram:
    task: place
    size: 0.055391322688957884
    facing_deg: 208.35542025841755
    height: null
    tilt_deg: 3.2361828084067668
- id: o4
  type: book
  at:
  - 0.8352645401416416
  - 0.38836590238452295
  yaw_deg: -27.024394823271965
  pictogram:
    task: hand-over
    size: 0.05950664628235963
    facing_deg: 180.93569118540216
    height: null
    tilt_deg: 8.706281966038567
- id: o5
  type: tea-box
  at:
  - 0.5626750628111206
  - 0.19357709198735257
  yaw_deg: 1.0345119394910327
  pictogram: null
