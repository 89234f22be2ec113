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
      - 141
      - 219
      - 64
      accent:
      - 164
      - 166
      - 148
      text: null
      seed: 16490007649130495200
  repeat:
  - 3.347238903297198
  - 4.834900638095953
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 153
      - 134
      - 86
      accent:
      - 246
      - 31
      - 242
      text: null
      seed: 5881142308763512118
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 49
      - 146
      - 136
      accent:
      - 99
      - 33
      - 189
      text: null
      seed: 5268349020619879021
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
  ambient: 0.47853498071989586
  diffuse: 0.5302453952117941
  direction:
  - -0.748075406636001
  - -0.24628452759013375
  - -1.0
  gain: 0.9421302927686313
objects:
- id: o0
  type: plate
  at:
  - 0.5475285036744542
  - -0.31065689622664494
  yaw_deg: 22.746007174571098
  pictogram:
    task: pick
    size: 0.06253311408153926
    facing_deg: 153.19092459091658
    height: null
    tilt_deg: 19.376730231669423
- id: o1
  type: tea-box
  at:
  - 0.4093030385101269
  - -0.18448340527537432
  yaw_deg: 28.519500338104386
  pictogram:
    task: hand-over
    size: 0.050039244458995866
    facing_deg: 163.9048210079963
    height: null
    tilt_deg: 1.6785230894155934
- id: o2
  type: bottle-juice
  at:
  - 0.8372609139668692
  - -0.3201698401598576
  yaw_deg: 15.815919466703775
  pictogram:
    task: hand-over
    size: 0.04673684352655364
    facing_deg: 160.084038584751
    height: null
    tilt_deg: 13.567058732482767
- id: o3
  type: mug-white
  at:
  - 0.5684734454554584
  - -0.007345916590600687
  yaw_deg: 6.4490545683661225
  pictogram:
    task: drink
    size: 0.06104602731471526
    facing_deg: 160.283777867588
    height: null
    tilt_deg: 13.958767857657936
- id: o4
  type: apple
  at:
  - 0.763479010742725
  - 0.29674687451765064
  yaw_deg: -12.31917357330342
  pictogram: null
- id: o5
  type: cup-red
  at:
  - 0.35143630396775655
  - 0.21048591125264765
  yaw_deg: -24.70590353603029
  pictogram:
    task: place
    size: 0.06885665965614446
    facing_deg: 148.05392400151936
    height: null
    tilt_deg: 4.954657704334888
- id: o6
  type: tea-box
  at:
  - 0.7702942757442683
  - -0.039728301583192766
  yaw_deg: 18.222290274050764
  pictogram:
    task: place
    size: 0.05680082107137711
    facing_deg: 176.06603171478127
    height: null
    tilt_deg: 6.100977487587342
- id: o7
  type: hairbrush
  at:
  - 0.9092605302885413
  - 0.37893528016734257
  yaw_deg: -0.8649235569721654
  pictogram:
    task: brush
    size: 0.05409539807300938
    facing_deg: 183.48292352222265
    height: null
    tilt_deg: 11.498184889263143
