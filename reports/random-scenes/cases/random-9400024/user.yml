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
      - 240
      - 220
      - 130
      accent:
      - 78
      - 94
      - 213
      text: null
      seed: 17771489551917082301
  repeat:
  - 9.389168888271108
  - 13.562132838613824
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 219
      - 21
      - 143
      accent:
      - 237
      - 50
      - 219
      text: null
      seed: 1169010591636018398
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5703753503815604
  diffuse: 0.3481344310706867
  direction:
  - -0.34143123986822776
  - 0.4819049716466226
  - -1.0
  gain: 0.6131252935300538
objects:
- id: o0
  type: bottle-water
  at:
  - 0.7574192787904919
  - 0.33786855653802467
  yaw_deg: 5.439541628756494
  pictogram:
    task: pick
    size: 0.04828988798892392
    facing_deg: 155.04743140308932
    height: null
    tilt_deg: 2.1565926272504177
- id: o1
  type: mug-white
  at:
  - 0.7203002592275104
  - -0.180060570997028
  yaw_deg: 29.67033556354864
  pictogram:
    task: pick
    size: 0.042120251304110574
    facing_deg: 190.18890301589272
    height: null
    tilt_deg: 17.547884584248084
- id: o2
  type: bottle-water
  at:
  - 0.6848028515842449
  - -0.4308237766126697
  yaw_deg: -15.991947826738752
  pictogram:
    task: pick
    size: 0.0412237201012315
    facing_deg: 186.9136358691187
    height: null
    tilt_deg: 17.023926577548668
- id: o3
  type: plate
  at:
  - 0.4669943755013182
  - 0.2078151624564038
  yaw_deg: 27.782701899348858
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.6218951120812547
  - 0.1487147291979319
  yaw_deg: -27.83132098457106
  pictogram:
    task: place
    size: 0.06452143196293048
    facing_deg: 150.9823622150906
    height: null
    tilt_deg: 1.271381618593841
- id: o5
  type: plate
  at:
  - 0.5166285686022936
  - -0.27523740615793124
  yaw_deg: 28.435919277136072
  pictogram:
    task: place
    size: 0.051759938240809863
    facing_deg: 150.93856352915554
    height: null
    tilt_deg: 18.03055105202242
- id: o6
  type: spoon
  at:
  - 0.8547821076574345
  - 0.20585493940469562
  yaw_deg: -21.084032172438498
  pictogram: null
