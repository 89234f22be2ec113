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
      - 21
      - 174
      - 238
      accent:
      - 28
      - 168
      - 98
      text: null
      seed: 1809255553012225591
  repeat:
  - 6.190933276623248
  - 8.942459177344693
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 187
      - 91
      - 140
      accent:
      - 66
      - 38
      - 128
      text: null
      seed: 3616404338740654228
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4954840949518504
  diffuse: 0.4860076911534111
  direction:
  - -0.24497793300928772
  - -0.7662651493082859
  - -1.0
  gain: 0.6400859422452462
objects:
- id: o0
  type: lamp
  at:
  - 0.6225184643494505
  - -0.21519023188724065
  yaw_deg: -29.66398388430686
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.7044016587627004
  - 0.11699951034758023
  yaw_deg: -22.21036009212391
  pictogram:
    task: pick
    size: 0.055851021731428155
    facing_deg: 197.44390574895152
    height: null
    tilt_deg: 9.874717720521705
- id: o2
  type: fork
  at:
  - 0.3425117879165231
  - -0.1449411734661375
  yaw_deg: -2.224241526707015
  pictogram:
    task: place
    size: 0.05320164849989926
    facing_deg: 170.8278115984988
    height: null
    tilt_deg: 7.545406004815671
- id: o3
  type: hairbrush
  at:
  - 0.3881470442983577
  - 0.44192703978513886
  yaw_deg: -20.999265763396583
  pictogram:
    task: place
    size: 0.0652896595916992
    facing_deg: 197.7898964757503
    height: null
    tilt_deg: 14.178558487129278
- id: o4
  type: hairbrush
  at:
  - 0.8241018552211272
  - 0.41684795414987086
  yaw_deg: -21.79477153222806
  pictogram:
    task: scratch
    size: 0.04238097890175005
    facing_deg: 193.6994210889043
    height: null
    tilt_deg: 3.7030433414498276
- id: o5
  type: plate
  at:
  - 0.6922930210187407
  - -0.36036367789526885
  yaw_deg: 26.631369748181584
  pictogram:
    task: pick
    size: 0.06606661856943696
    facing_deg: 156.01343512208427
    height: null
    tilt_deg: 7.875927266017118
