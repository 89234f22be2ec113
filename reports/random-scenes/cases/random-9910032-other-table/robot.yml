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
      - 224
      - 92
      - 117
      accent:
      - 152
      - 224
      - 26
      text: null
      seed: 3641478309393886681
  repeat:
  - 7.552478421526384
  - 10.909135497760333
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 40
      - 72
      - 204
      accent:
      - 137
      - 129
      - 37
      text: null
      seed: 7096040326693208539
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 178
      - 30
      - 144
      accent:
      - 85
      - 122
      - 46
      text: null
      seed: 13222088704294787470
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
  ambient: 0.5406888668685808
  diffuse: 0.58319492990382
  direction:
  - 0.16660287091424342
  - 0.66334584303926
  - -1.0
  gain: 0.9397877566293767
objects:
- id: o0
  type: spoon
  at:
  - 0.8029561692135949
  - 0.27595967049223996
  yaw_deg: 17.557649657048778
  pictogram:
    task: fill-cup
    size: 0.06944708608584604
    facing_deg: 156.92275961552303
    height: null
    tilt_deg: 10.702526392596337
- id: o1
  type: bottle-water
  at:
  - 0.4316077051938534
  - -0.438782279162942
  yaw_deg: -13.505872401486542
  pictogram:
    task: drink
    size: 0.06878633308162811
    facing_deg: 157.85337459754808
    height: null
    tilt_deg: 0.4123208505509979
- id: o2
  type: book
  at:
  - 0.911107283502618
  - -0.2164944388933704
  yaw_deg: -19.723754168039346
  pictogram:
    task: eat
    size: 0.044579387083052494
    facing_deg: 168.3559237651005
    height: null
    tilt_deg: 2.845810408585967
- id: o3
  type: cup-red
  at:
  - 0.5847916238363017
  - 0.43352286735006995
  yaw_deg: 19.64501301244607
  pictogram:
    task: stop
    size: 0.04913330854622448
    facing_deg: 167.02567422360164
    height: null
    tilt_deg: 8.946374142862329
- id: o4
  type: lamp
  at:
  - 0.6752742412231305
  - -0.32434981488358805
  yaw_deg: 17.44447751939382
  pictogram:
    task: scratch
    size: 0.051631310070653934
    facing_deg: 175.62726636663277
    height: null
    tilt_deg: 10.640602421144676
- id: o5
  type: bottle-water
  at:
  - 0.39746116479481886
  - 0.3056802288249314
  yaw_deg: 29.824646318107384
  pictogram:
    task: place
    size: 0.0580493098612325
    facing_deg: 203.02246618207968
    height: null
    tilt_deg: 13.82509691856795
