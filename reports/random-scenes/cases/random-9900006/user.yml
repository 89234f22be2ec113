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
  - 8.142123135559144
  - 11.760844529140986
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
      kind: wood
      base:
      - 27
      - 229
      - 156
      accent:
      - 104
      - 151
      - 249
      text: null
      seed: 10104476726059699893
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5739769958660236
  diffuse: 0.6095087684372775
  direction:
  - 0.6452013803662677
  - 0.13628044414297558
  - -1.0
  gain: 1.336781806379861
objects:
- id: o0
  type: hairbrush
  at:
  - 0.42133760713582535
  - -0.26138797991414303
  yaw_deg: -19.99234078096908
  pictogram:
    task: scratch
    size: 0.05182820672397734
    facing_deg: 165.64223248960963
    height: null
    tilt_deg: 2.597863216492091
- id: o1
  type: fork
  at:
  - 0.7012634579876056
  - 0.3967956177975307
  yaw_deg: 13.371150450944263
  pictogram:
    task: eat
    size: 0.06625729474555012
    facing_deg: 196.6682593980741
    height: null
    tilt_deg: 19.38029604083387
- id: o2
  type: cup-red
  at:
  - 0.8952059226980802
  - 0.14506677580293623
  yaw_deg: 22.13624426650729
  pictogram:
    task: place
    size: 0.04907646143560647
    facing_deg: 162.46774474530392
    height: null
    tilt_deg: 13.281311710868827
- id: o3
  type: tea-box
  at:
  - 0.4746682305591351
  - 0.28898832413938075
  yaw_deg: -11.49191151245127
  pictogram:
    task: pick
    size: 0.04185764680736268
    facing_deg: 202.23645857911598
    height: null
    tilt_deg: 8.887642047733507
- id: o4
  type: mug-white
  at:
  - 0.7594260390476162
  - -0.3999506739629122
  yaw_deg: -27.210799020605187
  pictogram:
    task: pick
    size: 0.05460527065257394
    facing_deg: 154.31263751292806
    height: null
    tilt_deg: 0.9282860181991825
- id: o5
  type: bottle-juice
  at:
  - 0.7588321468132845
  - 0.005905128548542838
  yaw_deg: 24.238251056166263
  pictogram:
    task: pick
    size: 0.041993618818316356
    facing_deg: 197.20878778245034
    height: null
    tilt_deg: 1.5176702916006946
