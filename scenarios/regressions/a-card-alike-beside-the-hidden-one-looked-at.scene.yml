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
      - 144
      - 235
      - 59
      accent:
      - 57
      - 114
      - 80
      text: null
      seed: 11340112431698402114
  repeat:
  - 3.2651421431353658
  - 4.716316428973306
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 98
      - 86
      - 45
      accent:
      - 177
      - 141
      - 100
      text: null
      seed: 3219913273677502098
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4089989828504049
  diffuse: 0.6922977635442346
  direction:
  - -0.6788378633712484
  - 0.4187819445933354
  - -1.0
  gain: 0.6105179685025482
objects:
- id: o0
  type: bottle-water
  at:
  - 0.7557346687980975
  - -0.22951577620749986
  yaw_deg: 14.359491098371365
  pictogram:
    task: place
    size: 0.0688332756875415
    facing_deg: 197.95890887880148
    height: null
    tilt_deg: 12.971915288887153
- id: o1
  type: lamp
  at:
  - 0.4266544192206654
  - -0.04351256896495244
  yaw_deg: -14.712662474912065
  pictogram:
    task: switch-light
    size: 0.06231300858722329
    facing_deg: 157.0544693348929
    height: null
    tilt_deg: 18.609540080984026
- id: o2
  type: lamp
  at:
  - 0.3536455224306096
  - -0.2910171902790363
  yaw_deg: 2.5049950831347587
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.796605027808983
  - 0.007886369314134356
  yaw_deg: 8.237112046954643
  pictogram:
    task: place
    size: 0.06472098488875605
    facing_deg: 192.16572187242195
    height: null
    tilt_deg: 1.5314864703997033
- id: o4
  type: tea-box
  at:
  - 0.6462470212629849
  - 0.15115358559101574
  yaw_deg: 15.085298929910785
  pictogram:
    task: hand-over
    size: 0.05886892455625847
    facing_deg: 197.1866992677539
    height: null
    tilt_deg: 13.721232526052422
- id: o5
  type: hairbrush
  at:
  - 0.5033023712351589
  - 0.3172277944204089
  yaw_deg: 24.377386448951242
  pictogram:
    task: pick
    size: 0.06169431742954515
    facing_deg: 170.67226110439148
    height: null
    tilt_deg: 17.28206463240464
- id: o6
  type: plate
  at:
  - 0.8418696591020642
  - 0.16814123245131826
  yaw_deg: 29.963745636477995
  pictogram:
    task: eat
    size: 0.06498004872946732
    facing_deg: 189.55514502079487
    height: null
    tilt_deg: 2.413117685795547
