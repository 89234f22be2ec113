table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 3.190284041019831
  - 4.6081880592508675
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 129
      - 223
      - 20
      accent:
      - 72
      - 247
      - 242
      text: null
      seed: 18350951113163835016
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 200
      - 177
      - 235
      accent:
      - 139
      - 165
      - 124
      text: null
      seed: 11136169805514061894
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
  ambient: 0.7033875925537931
  diffuse: 0.5692878315281613
  direction:
  - 0.030947097911500854
  - 0.11644039480430202
  - -1.0
  gain: 1.3748555320460247
objects:
- id: o0
  type: cup-red
  at:
  - 0.38475612809498316
  - -0.13073488557545118
  yaw_deg: -17.795893721158592
  pictogram:
    task: hand-over
    size: 0.04905343539532232
    facing_deg: 193.09451025947328
    height: null
    tilt_deg: 7.893424440268806
- id: o1
  type: apple
  at:
  - 0.4142100398411602
  - 0.21303519788839084
  yaw_deg: 11.020062147978855
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.5402485387417204
  - -0.34704121675583877
  yaw_deg: 28.664960882761612
  pictogram:
    task: hand-over
    size: 0.049347085416082695
    facing_deg: 153.77815933302097
    height: null
    tilt_deg: 8.771327014381143
- id: o3
  type: book
  at:
  - 0.32700126205095853
  - 0.41823023613870963
  yaw_deg: -18.897997226670977
  pictogram:
    task: pick
    size: 0.04244353514086042
    facing_deg: 179.36053555209747
    height: null
    tilt_deg: 13.353260872904723
- id: o4
  type: cup-red
  at:
  - 0.37281232360538685
  - -0.3750920659160454
  yaw_deg: 20.962680721671042
  pictogram:
    task: hand-over
    size: 0.058285185470955445
    facing_deg: 154.7051747564423
    height: null
    tilt_deg: 10.436085461838083
- id: o5
  type: mug-white
  at:
  - 0.9111585505794415
  - 0.04104412399483692
  yaw_deg: 11.57776057038592
  pictogram:
    task: hand-over
    size: 0.049834829484943576
    facing_deg: 163.51197607675036
    height: null
    tilt_deg: 12.148364288961808
- id: o6
  type: bottle-juice
  at:
  - 0.8837391234040863
  - 0.2306786698858094
  yaw_deg: 27.875518030654185
  pictogram:
    task: hand-over
    size: 0.04775357652097139
    facing_deg: 189.31047244070493
    height: null
    tilt_deg: 0.8925447649224472
