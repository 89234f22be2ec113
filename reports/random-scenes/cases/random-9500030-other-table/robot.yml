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
  - 7.621387963912552
  - 11.008671503429243
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 97
      - 193
      - 201
      accent:
      - 207
      - 213
      - 164
      text: null
      seed: 16611178362456449305
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5754086232784719
  diffuse: 0.3168253663041632
  direction:
  - 0.21157915514845804
  - -0.3604154668362529
  - -1.0
  gain: 0.9939940259116794
objects:
- id: o0
  type: apple
  at:
  - 0.7741411883055976
  - -0.10855335505689566
  yaw_deg: -16.496375137663676
  pictogram:
    task: pick
    size: 0.05742032011253157
    facing_deg: 211.24521069574206
    height: null
    tilt_deg: 13.956807899623445
- id: o1
  type: plate
  at:
  - 0.7397563611870904
  - 0.11727916789681991
  yaw_deg: 18.67094847978884
  pictogram:
    task: scratch
    size: 0.05315590901193485
    facing_deg: 209.8073204420677
    height: null
    tilt_deg: 12.80317815590827
- id: o2
  type: plate
  at:
  - 0.3639550464941085
  - -0.25210244599294096
  yaw_deg: -3.1556518481122673
  pictogram:
    task: scratch
    size: 0.05835496283398971
    facing_deg: 166.33163720997945
    height: null
    tilt_deg: 18.402763830573228
- id: o3
  type: fork
  at:
  - 0.6144494336001408
  - 0.21689139115288986
  yaw_deg: 2.0650176075524342
  pictogram:
    task: hand-over
    size: 0.06749692987542993
    facing_deg: 196.41026252604564
    height: null
    tilt_deg: 11.297762654577008
- id: o4
  type: tea-box
  at:
  - 0.41493551587115074
  - 0.25520720156930427
  yaw_deg: -17.740950188842813
  pictogram:
    task: place
    size: 0.04492034579176277
    facing_deg: 199.8100310708948
    height: null
    tilt_deg: 18.427389354680734
- id: o5
  type: plate
  at:
  - 0.6029189834447736
  - 0.43606694733706
  yaw_deg: 5.218402842527745
  pictogram:
    task: pick
    size: 0.06673419947759716
    facing_deg: 187.78999299928847
    height: null
    tilt_deg: 2.5247437773246073
- id: o6
  type: spoon
  at:
  - 0.5579913218353348
  - -0.3118266210127229
  yaw_deg: -23.594609621570196
  pictogram:
    task: fill-cup
    size: 0.04442242383885972
    facing_deg: 208.70192085510442
    height: null
    tilt_deg: 11.097510014195514
