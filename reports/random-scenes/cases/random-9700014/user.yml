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
      - 137
      - 84
      - 212
      accent:
      - 194
      - 180
      - 119
      text: null
      seed: 2241488160100560093
  repeat:
  - 2.052481344454929
  - 2.9646952753237863
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 71
      - 146
      - 183
      accent:
      - 106
      - 32
      - 134
      text: null
      seed: 6935150532221736543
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
  ambient: 0.48562502730016244
  diffuse: 0.5280750515185917
  direction:
  - 0.5535771385026902
  - 0.5486891796469557
  - -1.0
  gain: 1.2944462352059622
objects:
- id: o0
  type: cup-red
  at:
  - 0.4552645345632631
  - -0.3658612099940437
  yaw_deg: 5.1404494473684395
  pictogram:
    task: place
    size: 0.05940556782452486
    facing_deg: 197.68725255716436
    height: null
    tilt_deg: 12.520213659202387
- id: o1
  type: fork
  at:
  - 0.34782442312290307
  - 0.10358205198820221
  yaw_deg: 17.403120957847122
  pictogram:
    task: place
    size: 0.046175846891352706
    facing_deg: 212.13991423629935
    height: null
    tilt_deg: 5.9791441358518505
- id: o2
  type: mug-blue
  at:
  - 0.6922770076040381
  - -0.28896878983787305
  yaw_deg: -9.16076983570331
  pictogram:
    task: hand-over
    size: 0.06552475955209935
    facing_deg: 199.16974557596774
    height: null
    tilt_deg: 18.84561906777854
- id: o3
  type: mug-white
  at:
  - 0.5012417705821886
  - -0.15912641802810948
  yaw_deg: 3.173654949192695
  pictogram:
    task: pick
    size: 0.06978531688441272
    facing_deg: 166.6604941480011
    height: null
    tilt_deg: 15.381432147541428
- id: o4
  type: mug-blue
  at:
  - 0.7861497854228549
  - -0.040299591550355895
  yaw_deg: 10.834938347909223
  pictogram: null
- id: o5
  type: mug-blue
  at:
  - 0.5417518192226585
  - 0.07323819842265822
  yaw_deg: 21.91559906364953
  pictogram: null
- id: o6
  type: book
  at:
  - 0.8848669392601813
  - -0.2786259484565116
  yaw_deg: -8.51964456387109
  pictogram:
    task: pick
    size: 0.04892569427175418
    facing_deg: 155.28173760598764
    height: null
    tilt_deg: 9.932991645761962
