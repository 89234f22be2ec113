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
      - 75
      - 143
      - 26
      accent:
      - 105
      - 21
      - 188
      text: null
      seed: 5139063530400298093
  repeat:
  - 8.442468610744884
  - 12.194676882187055
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 125
      - 192
      - 28
      accent:
      - 147
      - 82
      - 122
      text: null
      seed: 4856899995755072982
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 65
      - 76
      - 177
      accent:
      - 96
      - 43
      - 83
      text: null
      seed: 2181506742117878312
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4304228304342962
  diffuse: 0.7715468691564215
  direction:
  - 0.001819894319743609
  - 0.3693783317018755
  - -1.0
  gain: 1.1200333797843793
objects:
- id: o0
  type: mug-white
  at:
  - 0.3771142680380297
  - 0.1100719866682029
  yaw_deg: 14.14038684823506
  pictogram:
    task: hand-over
    size: 0.05103944191379729
    facing_deg: 188.78303379606362
    height: null
    tilt_deg: 19.03976144560771
- id: o1
  type: tea-box
  at:
  - 0.5427341011813731
  - 0.3697196316241527
  yaw_deg: 27.208609822087013
  pictogram:
    task: switch-light
    size: 0.05683476295550853
    facing_deg: 208.45747770989868
    height: null
    tilt_deg: 9.417214533842051
- id: o2
  type: mug-white
  at:
  - 0.5887256579568972
  - -0.21057389437883442
  yaw_deg: -19.49255534469215
  pictogram:
    task: eat
    size: 0.06582909563008964
    facing_deg: 193.26165888523423
    height: null
    tilt_deg: 3.365537245153858
- id: o3
  type: fork
  at:
  - 0.37743876265187304
  - -0.10210523519223794
  yaw_deg: 25.847444436394724
  pictogram:
    task: switch-light
    size: 0.06432987410921213
    facing_deg: 184.39974062603005
    height: null
    tilt_deg: 11.200197190325056
- id: o4
  type: lamp
  at:
  - 0.7361185401000021
  - 0.06566983217349405
  yaw_deg: 26.552928127741346
  pictogram:
    task: fill-cup
    size: 0.04044901742346923
    facing_deg: 205.61828280353174
    height: null
    tilt_deg: 19.758425395388052
- id: o5
  type: apple
  at:
  - 0.4635850211118028
  - -0.32881337342693
  yaw_deg: 17.97393043467813
  pictogram:
    task: scratch
    size: 0.05049839285012433
    facing_deg: 196.57995487540447
    height: null
    tilt_deg: 1.9673374483338035
- id: o6
  type: spoon
  at:
  - 0.8184746894914416
  - -0.23468714789492837
  yaw_deg: 16.506134721897084
  pictogram:
    task: drink
    size: 0.056626484638216956
    facing_deg: 196.71634059259088
    height: null
    tilt_deg: 5.875841707638889
- id: o7
  type: fork
  at:
  - 0.36283229363172
  - 0.3812542676835635
  yaw_deg: 20.620846815085166
  pictogram: null
