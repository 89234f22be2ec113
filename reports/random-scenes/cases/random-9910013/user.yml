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
      - 187
      - 20
      - 172
      accent:
      - 118
      - 122
      - 202
      text: null
      seed: 8982697151619375825
  repeat:
  - 7.966523418804211
  - 11.507200493828305
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 163
      - 60
      - 207
      accent:
      - 178
      - 37
      - 164
      text: null
      seed: 1084549075145749669
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 79
      - 224
      - 96
      accent:
      - 141
      - 196
      - 206
      text: null
      seed: 1434041163443701783
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3333946335924583
  diffuse: 0.49711599422743313
  direction:
  - 0.04433292148840162
  - 0.6113682690453561
  - -1.0
  gain: 0.5973651209394328
objects:
- id: o0
  type: cup-red
  at:
  - 0.45111023901043923
  - -0.3139146386148622
  yaw_deg: 2.537066194948892
  pictogram:
    task: hand-over
    size: 0.041457021321843576
    facing_deg: 156.135341234713
    height: null
    tilt_deg: 3.192449078851931
- id: o1
  type: book
  at:
  - 0.6099884354268571
  - -0.19345678497809593
  yaw_deg: 12.613976675763986
  pictogram:
    task: hand-over
    size: 0.06963545786665346
    facing_deg: 184.00437671512861
    height: null
    tilt_deg: 11.606618135307794
- id: o2
  type: bottle-juice
  at:
  - 0.8552547765967544
  - -0.3597926817663675
  yaw_deg: 5.818507135809213
  pictogram:
    task: place
    size: 0.04864914272521172
    facing_deg: 209.62419584876113
    height: null
    tilt_deg: 10.725609098788876
- id: o3
  type: hairbrush
  at:
  - 0.4696219638425243
  - -0.1068091970594753
  yaw_deg: -12.877152791206726
  pictogram: null
- id: o4
  type: plate
  at:
  - 0.8178712265230932
  - 0.41055564412735923
  yaw_deg: -1.0757227014033148
  pictogram:
    task: eat
    size: 0.06224075367756002
    facing_deg: 159.80373359848826
    height: null
    tilt_deg: 2.217053544746177
- id: o5
  type: bottle-water
  at:
  - 0.4741344093343639
  - 0.22515594471053657
  yaw_deg: 2.5267388026310087
  pictogram:
    task: pick
    size: 0.05439608625802162
    facing_deg: 150.75332549582234
    height: null
    tilt_deg: 1.4092287831538597
