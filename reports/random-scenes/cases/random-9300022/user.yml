table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 7.772619291589331
  - 11.227116754517924
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 172
      - 124
      - 210
      accent:
      - 50
      - 49
      - 214
      text: null
      seed: 8958739612171736494
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 29
      - 92
      - 168
      accent:
      - 34
      - 161
      - 216
      text: null
      seed: 1865180719797557887
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5215404840367052
  diffuse: 0.9017580811122515
  direction:
  - 0.5769569237698124
  - 0.590485345258378
  - -1.0
  gain: 0.8616782823384753
objects:
- id: o0
  type: fork
  at:
  - 0.6909322171306727
  - -0.39698234458222253
  yaw_deg: -27.617929283173336
  pictogram:
    task: brush
    size: 0.046111388850149274
    facing_deg: 194.51549606698268
    height: null
    tilt_deg: 2.3549470016671448
- id: o1
  type: mug-blue
  at:
  - 0.6475919246527293
  - 0.22645211077819427
  yaw_deg: 17.551812035961134
  pictogram:
    task: hand-over
    size: 0.061592861437379964
    facing_deg: 184.7073964127186
    height: null
    tilt_deg: 7.338960984689442
- id: o2
  type: book
  at:
  - 0.4025679322762238
  - 0.44419124388451725
  yaw_deg: 14.709953874523116
  pictogram:
    task: scratch
    size: 0.04757784835885439
    facing_deg: 154.95603268748593
    height: null
    tilt_deg: 17.365126109718663
- id: o3
  type: plate
  at:
  - 0.5947417801016042
  - -0.19113704917714022
  yaw_deg: 24.087096455806574
  pictogram: null
- id: o4
  type: cup-red
  at:
  - 0.7919993705546148
  - -0.23855693179601462
  yaw_deg: 29.87457124263927
  pictogram:
    task: pick
    size: 0.06117907913734692
    facing_deg: 176.0056848581118
    height: null
    tilt_deg: 5.842907938074928
