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
  - 9.062898416434217
  - 13.090853268182759
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 76
      - 211
      - 90
      accent:
      - 187
      - 218
      - 85
      text: null
      seed: 1346012242336716680
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 183
      - 47
      - 175
      accent:
      - 241
      - 121
      - 202
      text: null
      seed: 13909225676874880262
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
  ambient: 0.41337391610813523
  diffuse: 0.31273412459679045
  direction:
  - 0.6840237989416835
  - -0.09939619331490168
  - -1.0
  gain: 0.7247172068600025
objects:
- id: o0
  type: lamp
  at:
  - 0.7901110899294066
  - 0.07552003673420034
  yaw_deg: -19.36643221891755
  pictogram:
    task: switch-light
    size: 0.06669368418578102
    facing_deg: 149.23165663044756
    height: null
    tilt_deg: 13.42705400657585
- id: o1
  type: hairbrush
  at:
  - 0.4478338284509783
  - -0.35786386741471277
  yaw_deg: -21.768974533091104
  pictogram:
    task: pick
    size: 0.06612240582984764
    facing_deg: 187.71348146548314
    height: null
    tilt_deg: 7.430744490102539
- id: o2
  type: bottle-juice
  at:
  - 0.7657020804999322
  - -0.15382239444335732
  yaw_deg: 26.92561144065307
  pictogram:
    task: hand-over
    size: 0.06206298062828895
    facing_deg: 151.54877610545816
    height: null
    tilt_deg: 5.16994967287514
- id: o3
  type: fork
  at:
  - 0.44200393238886587
  - 0.325962598027167
  yaw_deg: -2.298952159544516
  pictogram:
    task: pick
    size: 0.062164895799066394
    facing_deg: 206.43490497649407
    height: null
    tilt_deg: 6.587728317127475
