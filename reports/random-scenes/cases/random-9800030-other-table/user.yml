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
      - 79
      - 232
      - 125
      accent:
      - 183
      - 185
      - 199
      text: null
      seed: 6582847705070163742
  repeat:
  - 7.574333855825696
  - 10.940704458414894
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 148
      - 24
      - 21
      accent:
      - 159
      - 77
      - 21
      text: null
      seed: 13412742633961571860
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.483271184912953
  diffuse: 0.7270866788844479
  direction:
  - -0.2410869203205469
  - 0.5013437372073526
  - -1.0
  gain: 1.523094400960561
objects:
- id: o0
  type: lamp
  at:
  - 0.8853689963727867
  - 0.08638326210108538
  yaw_deg: 20.802080648014936
  pictogram:
    task: switch-light
    size: 0.05083829428272561
    facing_deg: 199.94147814766936
    height: null
    tilt_deg: 5.872252200475785
- id: o1
  type: fork
  at:
  - 0.7170407121602715
  - 0.20038275102561967
  yaw_deg: -0.7110998092177248
  pictogram:
    task: pick
    size: 0.04313778658402177
    facing_deg: 205.34061880822836
    height: null
    tilt_deg: 6.352534523674178
- id: o2
  type: bottle-water
  at:
  - 0.7656877367300371
  - -0.28385905737868733
  yaw_deg: 27.1738245582727
  pictogram:
    task: place
    size: 0.05514716528118803
    facing_deg: 150.58015950010542
    height: null
    tilt_deg: 18.667156875732303
- id: o3
  type: tea-box
  at:
  - 0.5127676943666897
  - -0.26026041153177387
  yaw_deg: -23.55526710857211
  pictogram:
    task: hand-over
    size: 0.048820147392821256
    facing_deg: 155.45254572544476
    height: null
    tilt_deg: 12.911460940989269
- id: o4
  type: hairbrush
  at:
  - 0.7136401991203642
  - 0.37891407384644626
  yaw_deg: -29.118771466294756
  pictogram:
    task: pick
    size: 0.04996429168976543
    facing_deg: 150.59440190232218
    height: null
    tilt_deg: 1.5101628929823185
