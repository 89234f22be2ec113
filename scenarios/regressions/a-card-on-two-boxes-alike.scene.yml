table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 151
      - 199
      - 129
      accent:
      - 203
      - 247
      - 206
      text: null
      seed: 12819187848432027359
  repeat:
  - 4.666986815716351
  - 6.741203178256951
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:fruits.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 138
      - 50
      - 217
      accent:
      - 129
      - 240
      - 108
      text: null
      seed: 13513443455436792934
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:board.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.43899042913901926
  diffuse: 0.4472865387294645
  direction:
  - 0.676924920379512
  - 0.16003377518252715
  - -1.0
  gain: 0.7095752195050269
objects:
- id: o0
  type: cup-red
  at:
  - 0.895291398938328
  - 0.1852967673723839
  yaw_deg: -6.315059027293245
  pictogram:
    task: pick
    size: 0.06553328013687454
    facing_deg: 152.12153354137905
    height: null
    tilt_deg: 4.34699644904295
- id: o1
  type: mug-white
  at:
  - 0.6918258056199277
  - -0.2726941431563625
  yaw_deg: 19.63597098491217
  pictogram:
    task: place
    size: 0.06237570440617364
    facing_deg: 212.67000343903698
    height: null
    tilt_deg: 18.385850848853742
- id: o2
  type: hairbrush
  at:
  - 0.6970618257616787
  - -0.08310986874650378
  yaw_deg: 10.843815706401955
  pictogram: null
- id: o3
  type: bottle-juice
  at:
  - 0.4644487848538388
  - -0.23084983291786926
  yaw_deg: 29.492873668182618
  pictogram:
    task: hand-over
    size: 0.05584703735392237
    facing_deg: 209.0788634450612
    height: null
    tilt_deg: 2.9903371832733283
- id: o4
  type: hairbrush
  at:
  - 0.8093611478198108
  - 0.4224761411604272
  yaw_deg: 25.208054167115492
  pictogram:
    task: scratch
    size: 0.059664148529530794
    facing_deg: 176.0557812596138
    height: null
    tilt_deg: 0.5705654871787535
- id: o5
  type: plate
  at:
  - 0.8200140306820668
  - -0.4012447753899464
  yaw_deg: 24.694384683175272
  pictogram: null
- id: o6
  type: bottle-juice
  at:
  - 0.34735492461233675
  - 0.11162523343808113
  yaw_deg: 7.5510034576704825
  pictogram:
    task: pick
    size: 0.06423999320398599
    facing_deg: 179.82378338290002
    height: null
    tilt_deg: 10.710617899774295
