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
      - 23
      - 229
      - 47
      accent:
      - 160
      - 214
      - 192
      text: null
      seed: 15793097151328700547
  repeat:
  - 7.476501890288983
  - 10.799391619306308
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 131
      - 121
      - 41
      accent:
      - 135
      - 221
      - 245
      text: null
      seed: 3053180799905404214
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.46767803495718924
  diffuse: 0.5601127235682203
  direction:
  - -0.4192129582020762
  - 0.48403619259943986
  - -1.0
  gain: 0.718358276381246
objects:
- id: o0
  type: mug-blue
  at:
  - 0.8224022558106314
  - -0.16234649705691245
  yaw_deg: -10.227708095799393
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.8230339026187098
  - 0.3300781137746994
  yaw_deg: 24.49029539182201
  pictogram:
    task: place
    size: 0.04702956807823095
    facing_deg: 147.73833687374798
    height: null
    tilt_deg: 5.514649483198215
- id: o2
  type: tea-box
  at:
  - 0.7526257162974803
  - 0.18505441657163946
  yaw_deg: 17.34836811975778
  pictogram:
    task: place
    size: 0.04411967736924564
    facing_deg: 210.95388015984287
    height: null
    tilt_deg: 8.091382985485662
- id: o3
  type: apple
  at:
  - 0.3889366157623407
  - 0.362344169363092
  yaw_deg: -9.75545080294981
  pictogram: null
- id: o4
  type: cup-red
  at:
  - 0.75540717626452
  - -0.3271124523917389
  yaw_deg: 7.167796921447476
  pictogram:
    task: pick
    size: 0.040448851510156945
    facing_deg: 194.8165225040583
    height: null
    tilt_deg: 2.409160361902467
- id: o5
  type: hairbrush
  at:
  - 0.5548243775556905
  - 0.09508699998936346
  yaw_deg: -20.008985218557143
  pictogram:
    task: place
    size: 0.06932895542495185
    facing_deg: 170.16634112576827
    height: null
    tilt_deg: 19.080873354569796
- id: o6
  type: cup-red
  at:
  - 0.6398283681637249
  - 0.3424819899961607
  yaw_deg: -29.891056392800515
  pictogram: null
