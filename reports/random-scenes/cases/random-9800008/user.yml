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
  - 8.672590864950791
  - 12.527075693817808
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 92
      - 82
      - 220
      accent:
      - 230
      - 133
      - 78
      text: null
      seed: 1000614775139463542
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3176806100613681
  diffuse: 0.8751503324973788
  direction:
  - 0.1995797969109947
  - -0.4416283100130791
  - -1.0
  gain: 0.8318893602715952
objects:
- id: o0
  type: bottle-water
  at:
  - 0.6047248137813985
  - -0.1521397843399908
  yaw_deg: 10.252528016224637
  pictogram:
    task: hand-over
    size: 0.06335223796137147
    facing_deg: 147.28330277894773
    height: null
    tilt_deg: 18.93733568272678
- id: o1
  type: lamp
  at:
  - 0.6785845195797878
  - -0.4263374265236641
  yaw_deg: -28.92194385933159
  pictogram:
    task: switch-light
    size: 0.04531712008065725
    facing_deg: 213.5650521018572
    height: null
    tilt_deg: 0.442286311261868
- id: o2
  type: lamp
  at:
  - 0.34177962004752555
  - 0.03750649568983029
  yaw_deg: -17.749757508317057
  pictogram:
    task: switch-light
    size: 0.04609103990490951
    facing_deg: 170.34275301534834
    height: null
    tilt_deg: 10.993767487771473
- id: o3
  type: book
  at:
  - 0.8889366119437065
  - 0.17239451862157404
  yaw_deg: -25.61032693060145
  pictogram: null
- id: o4
  type: mug-white
  at:
  - 0.7689747988870528
  - -0.043058241288039416
  yaw_deg: -15.795814993705068
  pictogram:
    task: hand-over
    size: 0.040895544269461494
    facing_deg: 174.73614321479286
    height: null
    tilt_deg: 11.59035967687759
- id: o5
  type: book
  at:
  - 0.6291282822268636
  - 0.21282136597760692
  yaw_deg: -4.201018847429346
  pictogram:
    task: pick
    size: 0.061413274546162515
    facing_deg: 183.94421096124884
    height: null
    tilt_deg: 5.01216883346479
- id: o6
  type: fork
  at:
  - 0.5126219386891866
  - -0.3345268557206199
  yaw_deg: 12.289306324960357
  pictogram:
    task: place
    size: 0.06904671858381438
    facing_deg: 208.9145113621332
    height: null
    tilt_deg: 0.37313612075221325
- id: o7
  type: hairbrush
  at:
  - 0.8418042162538336
  - -0.22032692535733
  yaw_deg: 21.934394151234955
  pictogram:
    task: place
    size: 0.06713183741522544
    facing_deg: 148.498003571563
    height: null
    tilt_deg: 7.138404887998848
