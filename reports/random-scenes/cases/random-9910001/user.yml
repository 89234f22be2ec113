table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 4.139442615670605
  - 5.9791948893019855
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 109
      - 200
      - 240
      accent:
      - 231
      - 55
      - 161
      text: null
      seed: 16095412409527917515
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.45281608429787135
  diffuse: 0.3447450539871649
  direction:
  - 0.5847401804926571
  - -0.7926084402339892
  - -1.0
  gain: 1.1118025874645188
objects:
- id: o0
  type: mug-white
  at:
  - 0.47879127477278205
  - -0.17257245617887254
  yaw_deg: -14.510864442359427
  pictogram:
    task: drink
    size: 0.044408188903901254
    facing_deg: 202.433885375586
    height: null
    tilt_deg: 1.9119673341026155
- id: o1
  type: apple
  at:
  - 0.8899989362656819
  - 0.19459886446269775
  yaw_deg: -25.826136852477383
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.9102700289836001
  - 0.35713784747256805
  yaw_deg: -17.36824139102973
  pictogram:
    task: pick
    size: 0.06423045491297208
    facing_deg: 190.89996879063236
    height: null
    tilt_deg: 10.671357746807875
- id: o3
  type: plate
  at:
  - 0.6643462613326645
  - -0.04750542261609976
  yaw_deg: -6.904464232926273
  pictogram:
    task: pick
    size: 0.05781230005028985
    facing_deg: 176.89275561348268
    height: null
    tilt_deg: 19.946476299929326
- id: o4
  type: spoon
  at:
  - 0.7241234064207664
  - -0.26458941557975574
  yaw_deg: 19.11306844543904
  pictogram:
    task: pick
    size: 0.043111140746032
    facing_deg: 198.59181734871075
    height: null
    tilt_deg: 11.769080758594296
- id: o5
  type: bottle-water
  at:
  - 0.33246592229094735
  - -0.06948866865826374
  yaw_deg: 1.8202153610704812
  pictogram: null
- id: o6
  type: fork
  at:
  - 0.5121499682335925
  - -0.38220169118464686
  yaw_deg: 12.294954005072476
  pictogram:
    task: place
    size: 0.047539819061567096
    facing_deg: 180.09953386896163
    height: null
    tilt_deg: 7.434021762676655
