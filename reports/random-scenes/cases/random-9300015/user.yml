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
  - 3.1805730761361044
  - 4.594161109974373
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
      - 98
      - 174
      - 161
      accent:
      - 119
      - 54
      - 229
      text: null
      seed: 11319795683168097203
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
  ambient: 0.573220326485957
  diffuse: 0.6167245764552014
  direction:
  - -0.03984266020337868
  - 0.43826883210781076
  - -1.0
  gain: 0.8084508727195017
objects:
- id: o0
  type: hairbrush
  at:
  - 0.5845117083639436
  - -0.3829884931207886
  yaw_deg: -28.881971350630685
  pictogram:
    task: hand-over
    size: 0.05317624292715412
    facing_deg: 160.05834863257584
    height: null
    tilt_deg: 8.103603854481406
- id: o1
  type: plate
  at:
  - 0.49292746205504756
  - 0.3471169185347286
  yaw_deg: -9.439135289709576
  pictogram:
    task: hand-over
    size: 0.04790993330043812
    facing_deg: 165.8363879285507
    height: null
    tilt_deg: 14.793248007243477
- id: o2
  type: bottle-juice
  at:
  - 0.832376014212877
  - -0.23741641643016226
  yaw_deg: -27.013433465362965
  pictogram:
    task: place
    size: 0.0548375096095265
    facing_deg: 191.29098434236653
    height: null
    tilt_deg: 12.321440736287364
- id: o3
  type: bottle-juice
  at:
  - 0.329569819238295
  - -0.37278711915941315
  yaw_deg: -25.622568840934758
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.8069045974301338
  - 0.22000816203960938
  yaw_deg: 28.305551277708446
  pictogram: null
- id: o5
  type: hairbrush
  at:
  - 0.33116518120771155
  - -0.12052150076714781
  yaw_deg: -26.362376179236882
  pictogram:
    task: eat
    size: 0.04671581499874404
    facing_deg: 194.19670501625257
    height: null
    tilt_deg: 6.696547495659235
- id: o6
  type: fork
  at:
  - 0.9097764883732661
  - -0.45407020119305214
  yaw_deg: 13.081142088912642
  pictogram:
    task: brush
    size: 0.0429468433194606
    facing_deg: 166.865040726094
    height: null
    tilt_deg: 16.716154563421924
- id: o7
  type: tea-box
  at:
  - 0.8554085854993666
  - -0.02777329074307318
  yaw_deg: 3.774570549154987
  pictogram:
    task: brush
    size: 0.05666153840249337
    facing_deg: 163.41313696919687
    height: null
    tilt_deg: 8.558340892097615
