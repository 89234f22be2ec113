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
      - 101
      - 151
      - 88
      accent:
      - 41
      - 233
      - 105
      text: null
      seed: 2555632516862422244
  repeat:
  - 9.121203955837267
  - 13.17507238065383
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 36
      - 247
      - 114
      accent:
      - 71
      - 171
      - 215
      text: null
      seed: 11594161083976421217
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
  ambient: 0.5714626527070904
  diffuse: 0.5154668972119666
  direction:
  - -0.34158941981316926
  - 0.3950391208033668
  - -1.0
  gain: 0.8695813935789385
objects:
- id: o0
  type: tea-box
  at:
  - 0.5038390753386417
  - 0.004202237935153619
  yaw_deg: 15.81453154335427
  pictogram:
    task: hand-over
    size: 0.06837142116735882
    facing_deg: 195.46817526776636
    height: null
    tilt_deg: 18.72123458787385
- id: o1
  type: mug-white
  at:
  - 0.7728531946042703
  - 0.04017395745891044
  yaw_deg: -7.202960973615102
  pictogram:
    task: pick
    size: 0.04942537742455191
    facing_deg: 161.5395532870971
    height: null
    tilt_deg: 2.127370006325733
- id: o2
  type: fork
  at:
  - 0.5808903607157117
  - -0.14377810893366857
  yaw_deg: -29.82278895217313
  pictogram:
    task: eat
    size: 0.044511255690437505
    facing_deg: 177.1394587352365
    height: null
    tilt_deg: 19.410612201868588
- id: o3
  type: mug-white
  at:
  - 0.7845878100630894
  - 0.2739449131453608
  yaw_deg: -2.6138637729623397
  pictogram: null
- id: o4
  type: fork
  at:
  - 0.739949502797369
  - -0.39069011256746644
  yaw_deg: -3.16913558499116
  pictogram:
    task: place
    size: 0.06588956035552618
    facing_deg: 214.70680710357112
    height: null
    tilt_deg: 6.557774142623827
- id: o5
  type: tea-box
  at:
  - 0.5216822751679748
  - -0.36713443427416914
  yaw_deg: 9.916459924022945
  pictogram: null
