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
      - 229
      - 113
      - 219
      accent:
      - 117
      - 235
      - 233
      text: null
      seed: 7095907217196503340
  repeat:
  - 5.894399350046381
  - 8.514132394511439
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 236
      - 155
      - 86
      accent:
      - 92
      - 226
      - 100
      text: null
      seed: 5951107192132017467
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 162
      - 238
      - 97
      accent:
      - 180
      - 32
      - 116
      text: null
      seed: 10131724906809609388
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
  ambient: 0.5323118392199857
  diffuse: 0.712780586339435
  direction:
  - -0.14161731521131493
  - -0.23334595043442796
  - -1.0
  gain: 0.827041605454198
objects:
- id: o0
  type: spoon
  at:
  - 0.41795075067368503
  - -0.42436794663949584
  yaw_deg: -7.387685357204752
  pictogram: null
- id: o1
  type: mug-white
  at:
  - 0.44394689529519893
  - 0.00034891414193669593
  yaw_deg: -0.23755229390834742
  pictogram:
    task: hand-over
    size: 0.06650280958011624
    facing_deg: 206.10037412975817
    height: null
    tilt_deg: 10.519335917180555
- id: o2
  type: lamp
  at:
  - 0.8252379473245164
  - 0.21943778056675517
  yaw_deg: 16.307748088181867
  pictogram:
    task: brush
    size: 0.05553643739427904
    facing_deg: 209.51429672594026
    height: null
    tilt_deg: 6.681046472369689
- id: o3
  type: apple
  at:
  - 0.3757893613673582
  - 0.16469981640922154
  yaw_deg: 2.193095769962568
  pictogram:
    task: hand-over
    size: 0.055836643877366254
    facing_deg: 190.81289221128208
    height: null
    tilt_deg: 1.6128290060482486
- id: o4
  type: bottle-juice
  at:
  - 0.41458390247058385
  - 0.37349131667589186
  yaw_deg: 3.6439586475119796
  pictogram:
    task: fill-cup
    size: 0.06835735241198537
    facing_deg: 203.33165231199717
    height: null
    tilt_deg: 18.02702971214257
- id: o5
  type: bottle-water
  at:
  - 0.6751633831732965
  - 0.10157963834655721
  yaw_deg: 28.456893113547046
  pictogram:
    task: brush
    size: 0.06094212176238834
    facing_deg: 214.53658844247698
    height: null
    tilt_deg: 19.89996997752025
- id: o6
  type: plate
  at:
  - 0.6907494642743308
  - -0.3437829351229234
  yaw_deg: -25.509940322890134
  pictogram:
    task: eat
    size: 0.04901545289768148
    facing_deg: 199.67768183418448
    height: null
    tilt_deg: 17.05523092408938
- id: o7
  type: book
  at:
  - 0.4683258737813011
  - -0.2163018131961585
  yaw_deg: 14.893237060920391
  pictogram:
    task: pick
    size: 0.06072816124020096
    facing_deg: 195.52346315085944
    height: null
    tilt_deg: 10.695642344353615
