table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 7.993191842480764
  - 11.545721550249992
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 161
      - 47
      - 234
      accent:
      - 195
      - 64
      - 31
      text: null
      seed: 3197723303415398867
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.44635894217327654
  diffuse: 0.5314940681056465
  direction:
  - 0.0388166945507884
  - 0.7567266844806408
  - -1.0
  gain: 0.7463336771930541
objects:
- id: o0
  type: bottle-water
  at:
  - 0.44540875200111785
  - -0.055018506780360715
  yaw_deg: -1.3741888588839686
  pictogram:
    task: pick
    size: 0.0418056988893397
    facing_deg: 161.13323063878863
    height: null
    tilt_deg: 15.416459495052695
- id: o1
  type: lamp
  at:
  - 0.638722895079536
  - 0.25448183081128645
  yaw_deg: 23.095301116565665
  pictogram:
    task: switch-light
    size: 0.06538151450067461
    facing_deg: 212.6285566198999
    height: null
    tilt_deg: 5.980892725677527
- id: o2
  type: apple
  at:
  - 0.9145709283340361
  - 0.4336534995637223
  yaw_deg: 21.666430178034382
  pictogram: null
- id: o3
  type: spoon
  at:
  - 0.6928541223875195
  - -0.2621407716416028
  yaw_deg: 5.890497219567671
  pictogram: null
- id: o4
  type: apple
  at:
  - 0.7631500375098478
  - 0.07603730174852714
  yaw_deg: -17.525807353454113
  pictogram: null
