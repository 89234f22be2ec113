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
      - 78
      - 51
      - 211
      accent:
      - 187
      - 54
      - 21
      text: null
      seed: 4818468957358557070
  repeat:
  - 4.4666167517217445
  - 6.4517797524869644
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 40
      - 94
      - 153
      accent:
      - 134
      - 98
      - 67
      text: null
      seed: 12478581870702899484
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 241
      - 115
      - 29
      accent:
      - 210
      - 193
      - 132
      text: null
      seed: 465823119897908956
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5308939726831648
  diffuse: 0.4166064361508269
  direction:
  - 0.7475705795958161
  - 0.762976129174876
  - -1.0
  gain: 1.135353429099192
objects:
- id: o0
  type: mug-blue
  at:
  - 0.4847549504558395
  - -0.17576374345366022
  yaw_deg: 24.72709804616415
  pictogram:
    task: place
    size: 0.06454886108212264
    facing_deg: 185.67506386896818
    height: null
    tilt_deg: 1.338446193774323
- id: o1
  type: plate
  at:
  - 0.6301067745921511
  - 0.19372660710953432
  yaw_deg: 24.039982011175816
  pictogram:
    task: place
    size: 0.05413487844642777
    facing_deg: 165.7669060933411
    height: null
    tilt_deg: 7.345373523677092
- id: o2
  type: fork
  at:
  - 0.4590665226070326
  - 0.4360141056579176
  yaw_deg: -24.38880937113874
  pictogram:
    task: eat
    size: 0.0610716271969115
    facing_deg: 181.56865264933725
    height: null
    tilt_deg: 2.8370994167045405
- id: o3
  type: bottle-water
  at:
  - 0.8120154805860716
  - -0.32907156030617357
  yaw_deg: -15.735702033916045
  pictogram: null
- id: o4
  type: mug-white
  at:
  - 0.8061918316527128
  - 0.11736247205292605
  yaw_deg: 26.64113357063077
  pictogram: null
- id: o5
  type: spoon
  at:
  - 0.6731585316175249
  - -0.1137475249987745
  yaw_deg: 23.492001100566554
  pictogram:
    task: pick
    size: 0.05574151919731457
    facing_deg: 195.69340206489738
    height: null
    tilt_deg: 16.67602201516842
- id: o6
  type: mug-white
  at:
  - 0.34842309547873485
  - 0.08709936916571177
  yaw_deg: 5.3436829476216445
  pictogram:
    task: drink
    size: 0.053554060483357
    facing_deg: 155.6053399725086
    height: null
    tilt_deg: 8.813344211649184
