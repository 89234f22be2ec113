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
      - 90
      - 86
      - 208
      accent:
      - 223
      - 54
      - 139
      text: null
      seed: 13435775021455088758
  repeat:
  - 8.335086618417014
  - 12.039569559935687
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
      kind: speckle
      base:
      - 150
      - 150
      - 81
      accent:
      - 38
      - 64
      - 99
      text: null
      seed: 17715536987469941238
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
  ambient: 0.34216266421008645
  diffuse: 0.46630930327360653
  direction:
  - 0.22786541246757364
  - -0.44974333240954323
  - -1.0
  gain: 0.6753127459769792
objects:
- id: o0
  type: mug-blue
  at:
  - 0.3330245668991814
  - 0.4407537153228937
  yaw_deg: -11.186439592748076
  pictogram:
    task: place
    size: 0.04328104786273114
    facing_deg: 212.93056791307657
    height: null
    tilt_deg: 16.97398931662374
- id: o1
  type: cup-red
  at:
  - 0.5090934727996644
  - -0.02622694445574432
  yaw_deg: -24.70733461834469
  pictogram:
    task: place
    size: 0.047041929210557824
    facing_deg: 181.44971758156657
    height: null
    tilt_deg: 18.15889155037135
- id: o2
  type: mug-white
  at:
  - 0.8211129747931486
  - -0.04021031585483046
  yaw_deg: -20.160105173643373
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.37929708774423304
  - -0.13907703392391077
  yaw_deg: 24.045261979364568
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.4690435352784741
  - -0.35953738370427946
  yaw_deg: -7.87654852617219
  pictogram: null
- id: o5
  type: mug-blue
  at:
  - 0.8918751365178799
  - 0.2882737015446161
  yaw_deg: -6.9076846982156646
  pictogram:
    task: pick
    size: 0.06603933461078615
    facing_deg: 167.5868948162272
    height: null
    tilt_deg: 11.8184009302257
- id: o6
  type: mug-white
  at:
  - 0.6272591092369847
  - 0.4519656759483608
  yaw_deg: -21.356035696360713
  pictogram:
    task: pick
    size: 0.04235587395676096
    facing_deg: 166.53736506857848
    height: null
    tilt_deg: 18.689143619554486
