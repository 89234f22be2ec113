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
      - 234
      - 196
      - 156
      accent:
      - 175
      - 139
      - 128
      text: null
      seed: 6787355089029365545
  repeat:
  - 5.943066357747174
  - 8.584429183412585
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 204
      - 58
      - 214
      accent:
      - 207
      - 148
      - 186
      text: null
      seed: 2343607970554113611
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3017444550854269
  diffuse: 0.4051584758824155
  direction:
  - -0.6956347463708458
  - 0.6794809863059594
  - -1.0
  gain: 0.8276833218345223
objects:
- id: o0
  type: fork
  at:
  - 0.7326491519479136
  - 0.26700297378595916
  yaw_deg: 9.595684102286825
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.7092795533390556
  - -0.19868920533134982
  yaw_deg: 19.523601250417585
  pictogram:
    task: place
    size: 0.06308241382455973
    facing_deg: 207.86092777625353
    height: null
    tilt_deg: 10.086591155241802
- id: o2
  type: cup-red
  at:
  - 0.8919596904910784
  - 0.42289866788969344
  yaw_deg: -11.78433382633441
  pictogram:
    task: hand-over
    size: 0.04744203910558288
    facing_deg: 146.07114401459157
    height: null
    tilt_deg: 19.787071708456256
- id: o3
  type: bottle-water
  at:
  - 0.4990266559844012
  - 0.011795278869609316
  yaw_deg: 18.243608981437156
  pictogram:
    task: place
    size: 0.05458906548900382
    facing_deg: 167.19757192017454
    height: null
    tilt_deg: 17.770101806004813
- id: o4
  type: fork
  at:
  - 0.5590420972723008
  - 0.22052256434243311
  yaw_deg: -20.21275003831844
  pictogram:
    task: eat
    size: 0.06337691982449471
    facing_deg: 185.24101060815173
    height: null
    tilt_deg: 2.355344184772421
- id: o5
  type: apple
  at:
  - 0.7908335466756587
  - 0.002724593227397776
  yaw_deg: -13.80803645116314
  pictogram: null
- id: o6
  type: fork
  at:
  - 0.5014104295166761
  - 0.37293984701377153
  yaw_deg: 21.970794131798577
  pictogram:
    task: eat
    size: 0.0661111527576183
    facing_deg: 151.86216144179244
    height: null
    tilt_deg: 19.63065517784628
- id: o7
  type: plate
  at:
  - 0.8855024373498352
  - -0.2869137937087101
  yaw_deg: -6.222359497237122
  pictogram:
    task: place
    size: 0.06804971561827247
    facing_deg: 195.88207963624848
    height: null
    tilt_deg: 11.520629906904114
