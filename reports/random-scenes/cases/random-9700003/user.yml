table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 187
      - 140
      - 128
      accent:
      - 219
      - 157
      - 130
      text: null
      seed: 2000757778168040405
  repeat:
  - 6.327586594327055
  - 9.139847302916857
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 238
      - 88
      - 169
      accent:
      - 70
      - 201
      - 183
      text: null
      seed: 18032430225137062689
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 177
      - 234
      - 125
      accent:
      - 106
      - 193
      - 108
      text: null
      seed: 16233283393538250650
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
  ambient: 0.6267956193038753
  diffuse: 0.6996086571285474
  direction:
  - 0.5111911472724171
  - 0.5575077163380322
  - -1.0
  gain: 0.6127693458584567
objects:
- id: o0
  type: tea-box
  at:
  - 0.6159524583063967
  - -0.35527022178939155
  yaw_deg: 5.164246158676022
  pictogram:
    task: place
    size: 0.06708265321449702
    facing_deg: 176.62118977065882
    height: null
    tilt_deg: 12.020058826939897
- id: o1
  type: mug-white
  at:
  - 0.4141392698203118
  - 0.21578394924967226
  yaw_deg: 23.03844062131091
  pictogram:
    task: place
    size: 0.0487483287200501
    facing_deg: 149.60093887466616
    height: null
    tilt_deg: 14.405318820929542
- id: o2
  type: bottle-juice
  at:
  - 0.7007841315408738
  - 0.03554658648567068
  yaw_deg: 21.961558406372355
  pictogram:
    task: pick
    size: 0.042894349593043606
    facing_deg: 198.0331037810651
    height: null
    tilt_deg: 12.850344549829709
- id: o3
  type: hairbrush
  at:
  - 0.8713587009419026
  - -0.2931222316075526
  yaw_deg: -6.293141762776351
  pictogram:
    task: place
    size: 0.052732994172954684
    facing_deg: 155.873527032086
    height: null
    tilt_deg: 5.1197759031339585
- id: o4
  type: spoon
  at:
  - 0.6859705928866986
  - 0.197371367164559
  yaw_deg: 29.71505675947416
  pictogram: null
- id: o5
  type: bottle-juice
  at:
  - 0.48856545206032953
  - -0.23167801280834197
  yaw_deg: 10.065891008613974
  pictogram:
    task: hand-over
    size: 0.053463385574371664
    facing_deg: 171.52202660416592
    height: null
    tilt_deg: 4.3574693719028845
- id: o6
  type: mug-blue
  at:
  - 0.383931125886259
  - -0.35404919671255025
  yaw_deg: -9.105511386964324
  pictogram: null
