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
  - 3.1200838930571013
  - 4.506787845526924
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 205
      - 163
      - 139
      accent:
      - 94
      - 98
      - 182
      text: null
      seed: 7880445531105547416
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 105
      - 138
      - 174
      accent:
      - 23
      - 194
      - 47
      text: null
      seed: 5479749526438479926
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3823533840466696
  diffuse: 0.7418038341384116
  direction:
  - -0.1783355928735073
  - -0.21969956337800411
  - -1.0
  gain: 0.6987344500104088
objects:
- id: o0
  type: fork
  at:
  - 0.33238166031778277
  - 0.05159255705851784
  yaw_deg: 20.978375296020587
  pictogram:
    task: scratch
    size: 0.046335898532058634
    facing_deg: 208.1372531678555
    height: null
    tilt_deg: 0.0960687317217701
- id: o1
  type: apple
  at:
  - 0.35811321497072945
  - -0.3831901243718715
  yaw_deg: 6.280005676082034
  pictogram:
    task: drink
    size: 0.05286073790177266
    facing_deg: 208.65264051033694
    height: null
    tilt_deg: 0.5451822347480695
- id: o2
  type: mug-blue
  at:
  - 0.7889636667048426
  - 0.4015655194045497
  yaw_deg: 17.007125195845624
  pictogram:
    task: scratch
    size: 0.05389089823599819
    facing_deg: 188.04246708259942
    height: null
    tilt_deg: 5.276550007939087
- id: o3
  type: tea-box
  at:
  - 0.3648743395795155
  - -0.13689439805182255
  yaw_deg: -4.0185682007187005
  pictogram:
    task: drink
    size: 0.05560596044862137
    facing_deg: 206.33586244686617
    height: null
    tilt_deg: 1.9099510282493215
- id: o4
  type: cup-red
  at:
  - 0.599589633863284
  - 0.09990002182622906
  yaw_deg: 0.7696695111227569
  pictogram: null
- id: o5
  type: spoon
  at:
  - 0.6653967367880312
  - -0.4505996551741583
  yaw_deg: -6.4040271391034445
  pictogram:
    task: pick
    size: 0.04944333619819503
    facing_deg: 211.97898409767112
    height: null
    tilt_deg: 7.120047771142377
- id: o6
  type: mug-white
  at:
  - 0.6961841248704616
  - -0.2282577975145728
  yaw_deg: 25.253037608432322
  pictogram:
    task: pick
    size: 0.06896567819116929
    facing_deg: 151.19187772668013
    height: null
    tilt_deg: 7.0826001851816045
