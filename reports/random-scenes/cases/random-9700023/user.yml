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
      - 158
      - 192
      - 119
      accent:
      - 213
      - 147
      - 219
      text: null
      seed: 8901623922561892397
  repeat:
  - 5.882639457545091
  - 8.497145883120687
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 154
      - 228
      - 111
      accent:
      - 245
      - 233
      - 190
      text: null
      seed: 4699292889791016825
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.506673754096295
  diffuse: 0.5407687760138787
  direction:
  - -0.5183519488495293
  - 0.2923354844703272
  - -1.0
  gain: 0.8829999882360493
objects:
- id: o0
  type: fork
  at:
  - 0.7033952078131414
  - -0.193445894224522
  yaw_deg: -29.47300971590601
  pictogram:
    task: eat
    size: 0.049423769290356266
    facing_deg: 188.06354958847695
    height: null
    tilt_deg: 8.520628438881946
- id: o1
  type: plate
  at:
  - 0.6579986864848001
  - 0.38871451328427437
  yaw_deg: 24.490649803174797
  pictogram:
    task: pick
    size: 0.06203497166903574
    facing_deg: 175.86848158013314
    height: null
    tilt_deg: 2.1355281569107065
- id: o2
  type: bottle-juice
  at:
  - 0.8232554793082446
  - 0.1274525241361671
  yaw_deg: 17.232780493378492
  pictogram:
    task: pick
    size: 0.05282462719799853
    facing_deg: 182.22343969702098
    height: null
    tilt_deg: 12.937699480703163
- id: o3
  type: tea-box
  at:
  - 0.36242293054765057
  - -0.40562721271385205
  yaw_deg: -22.829261440686977
  pictogram:
    task: hand-over
    size: 0.05991011765394437
    facing_deg: 152.63173531949158
    height: null
    tilt_deg: 2.5395988038782624
- id: o4
  type: spoon
  at:
  - 0.5764685220963504
  - -0.09137445383811885
  yaw_deg: 3.191554727885027
  pictogram:
    task: place
    size: 0.042327974242270285
    facing_deg: 196.60343010277415
    height: null
    tilt_deg: 12.822173343435
- id: o5
  type: bottle-water
  at:
  - 0.8857845841699583
  - -0.38701383232367115
  yaw_deg: -24.62582408813966
  pictogram:
    task: hand-over
    size: 0.06699369394967622
    facing_deg: 146.81612691386977
    height: null
    tilt_deg: 13.976019964001836
- id: o6
  type: lamp
  at:
  - 0.38074495329699765
  - -0.0715742280222421
  yaw_deg: -20.874162411328847
  pictogram:
    task: switch-light
    size: 0.0639430006185656
    facing_deg: 151.66192501764635
    height: null
    tilt_deg: 18.755404983573122
- id: o7
  type: lamp
  at:
  - 0.49126778108793295
  - 0.12512366918030926
  yaw_deg: -9.972575488592774
  pictogram:
    task: switch-light
    size: 0.04019246701542068
    facing_deg: 158.65375640244088
    height: null
    tilt_deg: 4.725218220839222
