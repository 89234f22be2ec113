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
  - 8.28899220047831
  - 11.972988734024225
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 87
      - 206
      - 158
      accent:
      - 98
      - 25
      - 172
      text: null
      seed: 12556775527998570384
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.44256832384920136
  diffuse: 0.40662104397487475
  direction:
  - 0.11585275405133477
  - 0.27501787865864924
  - -1.0
  gain: 1.1555359701846424
objects:
- id: o0
  type: book
  at:
  - 0.4162557015981641
  - 0.1574103914201711
  yaw_deg: -9.55176158449585
  pictogram: null
- id: o1
  type: bottle-water
  at:
  - 0.5004799822697068
  - -0.33664060367575566
  yaw_deg: 19.292569955367405
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.5861430845208543
  - 0.12669767750888009
  yaw_deg: 20.9400031264392
  pictogram:
    task: switch-light
    size: 0.04209281395845584
    facing_deg: 179.3065491286847
    height: null
    tilt_deg: 15.943843866225444
- id: o3
  type: bottle-juice
  at:
  - 0.820818047607091
  - -0.038857884897121144
  yaw_deg: 13.25085802882257
  pictogram:
    task: eat
    size: 0.04534176593125519
    facing_deg: 192.229474422226
    height: null
    tilt_deg: 14.681609830335866
- id: o4
  type: bottle-juice
  at:
  - 0.6143577810065833
  - 0.4134915095167946
  yaw_deg: -24.925181574941554
  pictogram:
    task: drink
    size: 0.0506890379449775
    facing_deg: 199.21355173409682
    height: null
    tilt_deg: 2.6818507959392512
- id: o5
  type: mug-white
  at:
  - 0.8804566552203772
  - 0.3112139956257674
  yaw_deg: -8.516265092474793
  pictogram:
    task: eat
    size: 0.04720677982272426
    facing_deg: 181.49776803114798
    height: null
    tilt_deg: 4.855198314206772
- id: o6
  type: plate
  at:
  - 0.7853517739180895
  - -0.2001706616170992
  yaw_deg: -10.629810294512243
  pictogram:
    task: brush
    size: 0.0614612150810603
    facing_deg: 179.40286690704676
    height: null
    tilt_deg: 12.17577211053336
- id: o7
  type: mug-blue
  at:
  - 0.5879025011247405
  - -0.14559435726613845
  yaw_deg: 27.969482570178606
  pictogram:
    task: eat
    size: 0.06625792444103693
    facing_deg: 162.99570003362612
    height: null
    tilt_deg: 6.856001520462902
