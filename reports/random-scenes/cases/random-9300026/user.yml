table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 3.138010662982241
  - 4.532682068752126
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 233
      - 36
      - 159
      accent:
      - 146
      - 140
      - 102
      text: null
      seed: 6213990553979078031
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
  ambient: 0.5110436272967984
  diffuse: 0.6220032454427983
  direction:
  - -0.364021655221578
  - 0.7572948477715371
  - -1.0
  gain: 0.9088634430189633
objects:
- id: o0
  type: hairbrush
  at:
  - 0.3274359876109233
  - 0.36246858658393677
  yaw_deg: -24.22098860347464
  pictogram:
    task: scratch
    size: 0.05083712194427383
    facing_deg: 202.04849996242672
    height: null
    tilt_deg: 6.506723402159187
- id: o1
  type: bottle-juice
  at:
  - 0.8597601689054014
  - -0.29077134533528987
  yaw_deg: -11.68127825206885
  pictogram:
    task: eat
    size: 0.05294821874416772
    facing_deg: 172.25010148755075
    height: null
    tilt_deg: 0.21143606253696934
- id: o2
  type: fork
  at:
  - 0.786223863579966
  - 0.3078684302024371
  yaw_deg: 16.13047356239496
  pictogram:
    task: switch-light
    size: 0.06136539442649444
    facing_deg: 180.54429735363556
    height: null
    tilt_deg: 6.076059886934755
- id: o3
  type: fork
  at:
  - 0.34200356023128325
  - 0.15540993033339376
  yaw_deg: -17.576621863466837
  pictogram:
    task: scratch
    size: 0.057235081410265495
    facing_deg: 163.54797774087197
    height: null
    tilt_deg: 12.41643120386179
