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
  - 3.652442370788343
  - 5.275750091138718
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 202
      - 207
      - 76
      accent:
      - 53
      - 79
      - 113
      text: null
      seed: 5409411511289914564
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 62
      - 172
      - 202
      accent:
      - 20
      - 106
      - 114
      text: null
      seed: 6676257616343822854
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
  ambient: 0.2969887395190852
  diffuse: 0.3817757212316593
  direction:
  - -0.7887420624494024
  - 0.6820665544436995
  - -1.0
  gain: 0.869017221859332
objects:
- id: o0
  type: mug-white
  at:
  - 0.7926605356275315
  - 0.17929610117922057
  yaw_deg: 12.412950656680529
  pictogram:
    task: place
    size: 0.04344528393852205
    facing_deg: 204.13338811264583
    height: null
    tilt_deg: 18.925500278205753
- id: o1
  type: fork
  at:
  - 0.8142101498052363
  - -0.001158896840687973
  yaw_deg: 2.3825418231084896
  pictogram:
    task: place
    size: 0.04768585974877975
    facing_deg: 206.58964598388056
    height: null
    tilt_deg: 18.200690885887468
- id: o2
  type: plate
  at:
  - 0.6344514292575575
  - 0.054518706526767075
  yaw_deg: -25.620888080186937
  pictogram:
    task: eat
    size: 0.04557753858542308
    facing_deg: 190.90115561314266
    height: null
    tilt_deg: 18.81807509194157
