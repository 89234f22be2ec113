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
      - 111
      - 99
      - 141
      accent:
      - 114
      - 113
      - 79
      text: null
      seed: 6186318505391365152
  repeat:
  - 4.146373446819743
  - 5.9892060898507395
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 67
      - 171
      - 69
      accent:
      - 79
      - 104
      - 103
      text: null
      seed: 17855226405921161578
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.46808465354038653
  diffuse: 0.32023815635240827
  direction:
  - 0.6147096869124178
  - 0.4425557449492108
  - -1.0
  gain: 1.201181831549203
objects:
- id: o0
  type: fork
  at:
  - 0.8167386152221134
  - -0.06564230311282859
  yaw_deg: 10.159637223712778
  pictogram:
    task: place
    size: 0.04112740463305271
    facing_deg: 171.6994653911141
    height: null
    tilt_deg: 12.522749944995176
- id: o1
  type: apple
  at:
  - 0.5845608176759973
  - -0.26229490269203987
  yaw_deg: 6.413983866370408
  pictogram: null
- id: o2
  type: tea-box
  at:
  - 0.7415155678859019
  - 0.3996656029023917
  yaw_deg: 24.599837541108684
  pictogram:
    task: place
    size: 0.06571559326305539
    facing_deg: 150.69327023096537
    height: null
    tilt_deg: 4.225367846773502
- id: o3
  type: bottle-water
  at:
  - 0.6449959991824497
  - 0.19952475891286517
  yaw_deg: 8.564732062699221
  pictogram:
    task: pick
    size: 0.05656582695279039
    facing_deg: 185.26162127647768
    height: null
    tilt_deg: 17.314993850341
- id: o4
  type: cup-red
  at:
  - 0.5152274623531653
  - 0.09512125476346932
  yaw_deg: 23.865024753457583
  pictogram:
    task: pick
    size: 0.06261413279072808
    facing_deg: 156.223114878583
    height: null
    tilt_deg: 12.755131991827584
- id: o5
  type: tea-box
  at:
  - 0.3315971050485415
  - 0.3499064015960869
  yaw_deg: -2.179228740441502
  pictogram:
    task: pick
    size: 0.05102446277120926
    facing_deg: 172.75633750914304
    height: null
    tilt_deg: 17.270563202098486
