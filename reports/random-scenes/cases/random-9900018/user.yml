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
      - 174
      - 181
      - 206
      accent:
      - 55
      - 108
      - 146
      text: null
      seed: 4424920159853445952
  repeat:
  - 4.846754514698148
  - 7.00086763234177
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 27
      - 209
      - 111
      accent:
      - 154
      - 117
      - 143
      text: null
      seed: 8635200674073460768
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 72
      - 231
      - 208
      accent:
      - 68
      - 249
      - 154
      text: null
      seed: 64361398201797923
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
  ambient: 0.3231495700988435
  diffuse: 0.3679750658648367
  direction:
  - 0.49575535006163207
  - -0.16122879430852277
  - -1.0
  gain: 1.3331751076755225
objects:
- id: o0
  type: lamp
  at:
  - 0.6844802446097414
  - -0.4444805543294663
  yaw_deg: 28.42769998091549
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.8686759925324357
  - -0.2946699855815961
  yaw_deg: 20.007142479019222
  pictogram:
    task: pick
    size: 0.04862450845130272
    facing_deg: 214.28751468058135
    height: null
    tilt_deg: 17.761176146694986
- id: o2
  type: tea-box
  at:
  - 0.41187498448492366
  - -0.08819804784751076
  yaw_deg: -3.810163211923129
  pictogram:
    task: pick
    size: 0.04410603989176709
    facing_deg: 150.87468175948405
    height: null
    tilt_deg: 8.590316711078149
- id: o3
  type: book
  at:
  - 0.702579636817714
  - 0.03420137621193318
  yaw_deg: 1.582258271381825
  pictogram: null
- id: o4
  type: book
  at:
  - 0.8858916270647896
  - -0.04429042561672674
  yaw_deg: 13.962580359919997
  pictogram: null
- id: o5
  type: book
  at:
  - 0.5599473091266675
  - -0.19428403707808384
  yaw_deg: -5.339175103607886
  pictogram:
    task: pick
    size: 0.053452314591634506
    facing_deg: 188.39111146325348
    height: null
    tilt_deg: 2.366268959218667
- id: o6
  type: hairbrush
  at:
  - 0.4200015874866648
  - 0.3035637564606173
  yaw_deg: -9.665609001964746
  pictogram:
    task: pick
    size: 0.05347128698775172
    facing_deg: 212.30119109187376
    height: null
    tilt_deg: 2.3957011619657065
- id: o7
  type: hairbrush
  at:
  - 0.5289591100203787
  - 0.11543355871382276
  yaw_deg: -2.018689118440289
  pictogram:
    task: pick
    size: 0.05640155603467085
    facing_deg: 147.49158532091428
    height: null
    tilt_deg: 6.163629551701608
