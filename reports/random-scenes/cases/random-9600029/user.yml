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
      - 59
      - 248
      - 59
      accent:
      - 95
      - 131
      - 232
      text: null
      seed: 4740009707172841627
  repeat:
  - 4.133388302871451
  - 5.9704497708143185
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 64
      - 117
      - 53
      accent:
      - 58
      - 44
      - 181
      text: null
      seed: 869870983464673034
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
  ambient: 0.4940656975628271
  diffuse: 0.40456788231595164
  direction:
  - -0.15925203236381869
  - 0.1085558916966125
  - -1.0
  gain: 0.8622055686696943
objects:
- id: o0
  type: lamp
  at:
  - 0.878111655488478
  - 0.43565824840477296
  yaw_deg: -9.729211341162877
  pictogram:
    task: switch-light
    size: 0.05514447131969838
    facing_deg: 214.7269294115494
    height: null
    tilt_deg: 19.934624202855925
- id: o1
  type: spoon
  at:
  - 0.44475294103406154
  - -0.32266021015416746
  yaw_deg: 19.973605730887883
  pictogram:
    task: eat
    size: 0.044144506801479966
    facing_deg: 177.2603866707998
    height: null
    tilt_deg: 12.564172386304326
- id: o2
  type: bottle-juice
  at:
  - 0.3942778902490033
  - 0.41289356301882063
  yaw_deg: -18.435158146900882
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.5223419606584427
  - -0.019214609674936337
  yaw_deg: 27.268015855842755
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.48668742413624216
  - 0.20945960429441712
  yaw_deg: -25.45691736689459
  pictogram:
    task: scratch
    size: 0.06950776667239399
    facing_deg: 187.83960947378958
    height: null
    tilt_deg: 14.600321681671527
- id: o5
  type: apple
  at:
  - 0.7338299870914411
  - 0.25758938171575635
  yaw_deg: -17.62755767066322
  pictogram: null
