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
      - 173
      - 133
      - 51
      accent:
      - 109
      - 198
      - 47
      text: null
      seed: 4798725099974572771
  repeat:
  - 5.735875671902919
  - 8.285153748304216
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
      kind: wood
      base:
      - 233
      - 211
      - 181
      accent:
      - 226
      - 235
      - 94
      text: null
      seed: 6123067498881947541
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.41708273808273594
  diffuse: 0.28304740549869273
  direction:
  - -0.05015272892480915
  - 0.3470130414069641
  - -1.0
  gain: 0.8394327910854972
objects:
- id: o0
  type: apple
  at:
  - 0.6754812686539636
  - 0.0374938126690898
  yaw_deg: 26.621565233937943
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.9000402895366109
  - -0.11015828351806185
  yaw_deg: -29.656589055325703
  pictogram:
    task: place
    size: 0.060653028091541675
    facing_deg: 178.56728557740905
    height: null
    tilt_deg: 15.469784066395743
- id: o2
  type: bottle-juice
  at:
  - 0.4902560101679002
  - -0.3907027867316993
  yaw_deg: 22.083567274244736
  pictogram:
    task: place
    size: 0.06915382412732798
    facing_deg: 163.74958162778879
    height: null
    tilt_deg: 8.351216258937422
- id: o3
  type: mug-blue
  at:
  - 0.6830633273057817
  - -0.15590136232147295
  yaw_deg: -23.851580197205312
  pictogram:
    task: hand-over
    size: 0.04667428371855456
    facing_deg: 151.80094209279213
    height: null
    tilt_deg: 0.9974256641293167
- id: o4
  type: tea-box
  at:
  - 0.3572238185177729
  - 0.22292771038160517
  yaw_deg: 8.33813349821672
  pictogram: null
- id: o5
  type: plate
  at:
  - 0.46350101698389345
  - 0.3720186540379722
  yaw_deg: 8.855028696221787
  pictogram:
    task: eat
    size: 0.06287621616723776
    facing_deg: 161.7690382460653
    height: null
    tilt_deg: 16.827331169358814
