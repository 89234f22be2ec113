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
  - 6.172238709697165
  - 8.915455914007017
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 30
      - 230
      - 160
      accent:
      - 141
      - 234
      - 137
      text: null
      seed: 15609675380797644368
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.40319917870051825
  diffuse: 0.34191681562877424
  direction:
  - -0.7658649206015188
  - 0.05814960089495291
  - -1.0
  gain: 0.6205524397386187
objects:
- id: o0
  type: plate
  at:
  - 0.6746844927583596
  - -0.2600159235672647
  yaw_deg: 6.858958876940399
  pictogram:
    task: place
    size: 0.058916763349976725
    facing_deg: 148.95677440529693
    height: null
    tilt_deg: 16.573640830739084
- id: o1
  type: plate
  at:
  - 0.5060271630552888
  - 0.07164041918894926
  yaw_deg: 3.4000156913211725
  pictogram:
    task: place
    size: 0.05851863588493342
    facing_deg: 206.88681315803225
    height: null
    tilt_deg: 0.4100494178300096
- id: o2
  type: tea-box
  at:
  - 0.7515780346688196
  - 0.45350425472970457
  yaw_deg: 25.24074717700026
  pictogram:
    task: pick
    size: 0.056561828011079666
    facing_deg: 181.10449507092326
    height: null
    tilt_deg: 15.255113593903108
- id: o3
  type: fork
  at:
  - 0.3297611991147221
  - -0.2032734294476183
  yaw_deg: -0.6961337305845952
  pictogram: null
- id: o4
  type: book
  at:
  - 0.3739030572424684
  - 0.33821013101064645
  yaw_deg: -22.51972385641665
  pictogram:
    task: place
    size: 0.0662076868658306
    facing_deg: 176.27287973202414
    height: null
    tilt_deg: 7.8097411368128755
