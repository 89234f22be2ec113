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
  - 6.628496658628407
  - 9.574495173574364
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 248
      - 78
      - 212
      accent:
      - 63
      - 206
      - 228
      text: null
      seed: 3478681120712743476
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 232
      - 144
      - 213
      accent:
      - 110
      - 194
      - 185
      text: null
      seed: 10587607528397241866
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
  ambient: 0.5891669285044046
  diffuse: 0.6684325461983701
  direction:
  - -0.07871959402262863
  - -0.503992737154638
  - -1.0
  gain: 1.5359389282728664
objects:
- id: o0
  type: plate
  at:
  - 0.6616065988072283
  - -0.34527318446145955
  yaw_deg: 26.46941779728298
  pictogram:
    task: eat
    size: 0.04553204531528685
    facing_deg: 167.0461852115666
    height: null
    tilt_deg: 18.34309982140846
- id: o1
  type: bottle-water
  at:
  - 0.879182455699097
  - 0.18074514631844307
  yaw_deg: 7.203461714685233
  pictogram: null
- id: o2
  type: fork
  at:
  - 0.44484955447679936
  - -0.3614787929992242
  yaw_deg: -24.479205256056687
  pictogram:
    task: eat
    size: 0.055808325134338796
    facing_deg: 192.73126017223484
    height: null
    tilt_deg: 17.64403898725519
