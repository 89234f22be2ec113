table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 110
      - 114
      - 150
      accent:
      - 131
      - 46
      - 55
      text: null
      seed: 12845793142672099625
  repeat:
  - 5.476965628014893
  - 7.91117257379929
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 205
      - 202
      - 20
      accent:
      - 94
      - 102
      - 208
      text: null
      seed: 2834465357749106264
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 80
      - 154
      - 33
      accent:
      - 117
      - 67
      - 148
      text: null
      seed: 8338867178023254628
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3939393607825888
  diffuse: 0.3478314719519343
  direction:
  - 0.5430197566001636
  - 0.5487804509528584
  - -1.0
  gain: 1.1496764784303373
objects:
- id: o0
  type: mug-white
  at:
  - 0.4095149444269362
  - 0.025562737478495648
  yaw_deg: 5.8363532625074726
  pictogram:
    task: hand-over
    size: 0.06573369989891807
    facing_deg: 175.17959655254185
    height: null
    tilt_deg: 15.82181871295365
- id: o1
  type: spoon
  at:
  - 0.6681572607733868
  - 0.30709148541526177
  yaw_deg: 20.361590257240422
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.8855251172635139
  - -0.2066570923005355
  yaw_deg: 2.3020544575243065
  pictogram: null
- id: o3
  type: hairbrush
  at:
  - 0.4480577143259943
  - -0.44824224527557366
  yaw_deg: 4.942778258691945
  pictogram:
    task: brush
    size: 0.06783208436012698
    facing_deg: 187.43570247877238
    height: null
    tilt_deg: 3.227774986012295
- id: o4
  type: cup-red
  at:
  - 0.6814091365050383
  - 0.07979987921741359
  yaw_deg: -22.182802822553352
  pictogram: null
