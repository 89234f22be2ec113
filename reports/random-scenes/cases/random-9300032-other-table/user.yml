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
      - 105
      - 22
      - 200
      accent:
      - 147
      - 146
      - 21
      text: null
      seed: 7312128362510018949
  repeat:
  - 6.409013974809275
  - 9.257464630280063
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
      kind: checks
      base:
      - 138
      - 48
      - 192
      accent:
      - 204
      - 80
      - 216
      text: null
      seed: 3544092555956806440
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.49840634882230644
  diffuse: 0.5299773397221827
  direction:
  - -0.41191542374402135
  - 0.0616148028937189
  - -1.0
  gain: 1.00186971320592
objects:
- id: o0
  type: mug-white
  at:
  - 0.7151437066578786
  - -0.4217505262446044
  yaw_deg: -23.445272640863575
  pictogram:
    task: pick
    size: 0.04993401095074594
    facing_deg: 194.84875713610026
    height: null
    tilt_deg: 18.228891626380587
- id: o1
  type: apple
  at:
  - 0.49377703072006773
  - -0.19600901968232898
  yaw_deg: -2.4517573448262837
  pictogram:
    task: switch-light
    size: 0.04923132824719688
    facing_deg: 161.85014672760468
    height: null
    tilt_deg: 9.109394453496868
- id: o2
  type: lamp
  at:
  - 0.89529440446578
  - 0.3850272058841524
  yaw_deg: 29.624405449689448
  pictogram:
    task: switch-light
    size: 0.05847588482789873
    facing_deg: 157.93995173853904
    height: null
    tilt_deg: 15.264723579810742
- id: o3
  type: spoon
  at:
  - 0.8239861877454735
  - 0.07081724688504068
  yaw_deg: 18.867521743548757
  pictogram:
    task: pick
    size: 0.05443948575303183
    facing_deg: 172.36890907096
    height: null
    tilt_deg: 15.101268658698249
- id: o4
  type: plate
  at:
  - 0.5173152149087967
  - 0.3653307957117113
  yaw_deg: 24.716532064232844
  pictogram:
    task: drink
    size: 0.049064484250531476
    facing_deg: 208.22211192156973
    height: null
    tilt_deg: 9.052741514043499
- id: o5
  type: mug-blue
  at:
  - 0.7421131171594483
  - 0.31135692220688194
  yaw_deg: 2.206447211761592
  pictogram: null
- id: o6
  type: lamp
  at:
  - 0.827317119793452
  - -0.26598166350057273
  yaw_deg: 11.130788264375802
  pictogram:
    task: scratch
    size: 0.04743076813975998
    facing_deg: 179.7599287253388
    height: null
    tilt_deg: 15.354006798950115
- id: o7
  type: plate
  at:
  - 0.423092666781519
  - 0.0016063000789576344
  yaw_deg: -10.535131569728865
  pictogram:
    task: brush
    size: 0.056487575134029924
    facing_deg: 153.4308138530356
    height: null
    tilt_deg: 6.840098069799785
