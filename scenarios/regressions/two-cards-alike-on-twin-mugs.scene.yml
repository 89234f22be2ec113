table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:graf1.png
      crop: null
  repeat:
  - 6.675623869515171
  - 9.642567811521912
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:graf1.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 23
      - 113
      - 55
      accent:
      - 116
      - 52
      - 77
      text: null
      seed: 7017838179256897105
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:baboon.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.41447248037227635
  diffuse: 0.3471055091713953
  direction:
  - -0.34862884468739214
  - 0.1309105133809194
  - -1.0
  gain: 0.926694041803344
objects:
- id: o0
  type: mug-white
  at:
  - 0.7881085187236089
  - -0.3855785787878867
  yaw_deg: 4.23381089816489
  pictogram:
    task: drink
    size: 0.06443956320302148
    facing_deg: 164.14734656898278
    height: null
    tilt_deg: 19.39683367434677
- id: o1
  type: plate
  at:
  - 0.6059708748076976
  - -0.08809623325113286
  yaw_deg: 7.119845186557136
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.540589256742652
  - 0.20172706121574935
  yaw_deg: 1.282557388867012
  pictogram:
    task: drink
    size: 0.057537014353502336
    facing_deg: 189.81390602432134
    height: null
    tilt_deg: 2.175122929462363
- id: o3
  type: apple
  at:
  - 0.5775290811289185
  - -0.38438751191246484
  yaw_deg: 22.74996771434597
  pictogram: null
- id: o4
  type: fork
  at:
  - 0.6237875239250311
  - 0.40536901100149003
  yaw_deg: -10.719734446966296
  pictogram:
    task: eat
    size: 0.06555119353589793
    facing_deg: 177.46580538920816
    height: null
    tilt_deg: 4.78827917189665
- id: o5
  type: bottle-juice
  at:
  - 0.3992413931904777
  - -0.026824601234660683
  yaw_deg: 9.879239225635857
  pictogram: null
