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
  - 8.751971798287778
  - 12.641737041971236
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
      kind: speckle
      base:
      - 141
      - 230
      - 57
      accent:
      - 162
      - 164
      - 238
      text: null
      seed: 9159622995824290926
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.3940107885843332
  diffuse: 0.6395158481242317
  direction:
  - -0.43891984858200744
  - -0.6935891113622135
  - -1.0
  gain: 0.568808583031488
objects:
- id: o0
  type: cup-red
  at:
  - 0.37304317822466265
  - 0.31269733783032516
  yaw_deg: -3.4350238976958636
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.612759852721117
  - 0.352012748067426
  yaw_deg: 7.333486187211648
  pictogram: null
- id: o2
  type: tea-box
  at:
  - 0.7749009028507454
  - 0.3157712701533994
  yaw_deg: 18.911825708300015
  pictogram:
    task: pick
    size: 0.05151695681632393
    facing_deg: 185.8028854394478
    height: null
    tilt_deg: 11.769532278214285
- id: o3
  type: cup-red
  at:
  - 0.5019038009573272
  - 0.11602527089956799
  yaw_deg: -7.518862970615871
  pictogram:
    task: pick
    size: 0.051430478990738784
    facing_deg: 184.14502656250582
    height: null
    tilt_deg: 3.9350929176516525
- id: o4
  type: fork
  at:
  - 0.7037058959130031
  - -0.34966333221901835
  yaw_deg: 20.64903941308514
  pictogram:
    task: eat
    size: 0.04477139850529236
    facing_deg: 183.47424040435197
    height: null
    tilt_deg: 1.8445965475530235
- id: o5
  type: bottle-juice
  at:
  - 0.38885285201465536
  - -0.3106507777247116
  yaw_deg: 25.696919174200858
  pictogram: null
- id: o6
  type: mug-blue
  at:
  - 0.4610622490738553
  - -0.09318649405202706
  yaw_deg: -24.55200938618628
  pictogram:
    task: drink
    size: 0.06380606584524143
    facing_deg: 210.11742148749167
    height: null
    tilt_deg: 16.873984754739656
- id: o7
  type: tea-box
  at:
  - 0.6894002488571338
  - -0.0010551687649189567
  yaw_deg: 1.392159673646912
  pictogram:
    task: place
    size: 0.05220881433563855
    facing_deg: 152.31368257524116
    height: null
    tilt_deg: 15.111401572126667
