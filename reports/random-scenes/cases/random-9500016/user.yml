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
  - 9.210150822002797
  - 13.303551187337373
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 111
      - 193
      - 209
      accent:
      - 142
      - 225
      - 53
      text: null
      seed: 4354850292308181628
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.46945774999159506
  diffuse: 0.7638048108546311
  direction:
  - 0.26740121796788796
  - -0.21687064345388518
  - -1.0
  gain: 0.7065280579552383
objects:
- id: o0
  type: apple
  at:
  - 0.667931876268198
  - 0.3860781393542192
  yaw_deg: -5.092173008501458
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.42643556787963366
  - -0.35334189769363705
  yaw_deg: 24.912624725513894
  pictogram:
    task: place
    size: 0.0445565355343943
    facing_deg: 182.55312452621177
    height: null
    tilt_deg: 12.411583420026586
- id: o2
  type: mug-blue
  at:
  - 0.9145971457147768
  - 0.45268938158985483
  yaw_deg: 6.480837779658003
  pictogram:
    task: place
    size: 0.06042059330614841
    facing_deg: 178.9809564582064
    height: null
    tilt_deg: 10.03581199609879
- id: o3
  type: book
  at:
  - 0.6143125619561779
  - 0.2337061628618664
  yaw_deg: 21.08089980259321
  pictogram:
    task: pick
    size: 0.04518567400733756
    facing_deg: 190.1220903535912
    height: null
    tilt_deg: 13.13503443673424
- id: o4
  type: mug-white
  at:
  - 0.8371512071730897
  - 0.2669609884646139
  yaw_deg: 26.83431822563783
  pictogram:
    task: drink
    size: 0.046111168371785735
    facing_deg: 153.42151865711025
    height: null
    tilt_deg: 8.899746792663965
- id: o5
  type: mug-white
  at:
  - 0.7316111503870136
  - -0.33826682402736846
  yaw_deg: 9.095099451726007
  pictogram: null
- id: o6
  type: tea-box
  at:
  - 0.47635119154784455
  - -0.20085512528530614
  yaw_deg: 24.481703133510003
  pictogram: null
