table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 133
      - 202
      - 104
      accent:
      - 224
      - 159
      - 132
      text: null
      seed: 17394832594227922695
  repeat:
  - 2.8088095268390916
  - 4.057169316545354
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 201
      - 128
      - 187
      accent:
      - 56
      - 153
      - 30
      text: null
      seed: 7755381629568987931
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
  ambient: 0.6448456176286644
  diffuse: 0.5845803269074282
  direction:
  - 0.6314949976415616
  - -0.7420600226454828
  - -1.0
  gain: 0.619786844643401
objects:
- id: o0
  type: lamp
  at:
  - 0.49979491886269944
  - 0.36349415545212893
  yaw_deg: -0.4363246558541931
  pictogram:
    task: switch-light
    size: 0.04583861385394844
    facing_deg: 145.12779948534293
    height: null
    tilt_deg: 19.27852241030315
- id: o1
  type: mug-white
  at:
  - 0.7376767670758319
  - 0.29512677422385414
  yaw_deg: -6.735961873640868
  pictogram:
    task: pick
    size: 0.05964807414079219
    facing_deg: 193.09729870405909
    height: null
    tilt_deg: 12.055576121977305
- id: o2
  type: mug-blue
  at:
  - 0.9025578127982551
  - -0.02536069825191252
  yaw_deg: 29.19413531336619
  pictogram:
    task: hand-over
    size: 0.052993190531668934
    facing_deg: 210.3551138202446
    height: null
    tilt_deg: 14.342122445463485
