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
      - 27
      - 240
      - 188
      accent:
      - 227
      - 209
      - 114
      text: null
      seed: 3370418215251080954
  repeat:
  - 9.438835551572769
  - 13.633873574493999
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 122
      - 93
      - 181
      accent:
      - 172
      - 53
      - 188
      text: null
      seed: 6232043814029248928
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4805223575166475
  diffuse: 0.3468893874941017
  direction:
  - 0.6282760680246724
  - -0.5787416755207744
  - -1.0
  gain: 0.9845407491316187
objects:
- id: o0
  type: cup-red
  at:
  - 0.3327635478509763
  - 0.2596179499846297
  yaw_deg: 16.515535265595005
  pictogram: null
- id: o1
  type: fork
  at:
  - 0.6050060286631552
  - 0.30091309515709996
  yaw_deg: -4.677864857973422
  pictogram:
    task: place
    size: 0.056765577530249925
    facing_deg: 165.53388217178053
    height: null
    tilt_deg: 19.022999000546662
- id: o2
  type: spoon
  at:
  - 0.9088288523672776
  - -0.09858261374314875
  yaw_deg: -3.581670777532917
  pictogram:
    task: eat
    size: 0.04801416405276664
    facing_deg: 179.22943107960776
    height: null
    tilt_deg: 3.051093272782195
