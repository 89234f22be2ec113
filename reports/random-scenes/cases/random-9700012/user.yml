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
  - 4.9138298966891245
  - 7.097754295217625
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 39
      - 121
      - 149
      accent:
      - 102
      - 48
      - 242
      text: null
      seed: 13352648423212493732
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 170
      - 104
      - 162
      accent:
      - 157
      - 28
      - 58
      text: null
      seed: 8540646812262159342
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
  ambient: 0.5889517641614049
  diffuse: 0.514637953010098
  direction:
  - 0.004306843440224695
  - 0.6709510569569392
  - -1.0
  gain: 0.729597111474746
objects:
- id: o0
  type: hairbrush
  at:
  - 0.5031353924094734
  - 0.08979465886560566
  yaw_deg: -10.166253092089086
  pictogram:
    task: brush
    size: 0.058426828028823555
    facing_deg: 200.8134665529969
    height: null
    tilt_deg: 0.04365686159472304
- id: o1
  type: tea-box
  at:
  - 0.4310281310931419
  - -0.23076380326742793
  yaw_deg: -13.349983432586289
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.9158285817481855
  - 0.358672876362351
  yaw_deg: 0.12814077806834945
  pictogram:
    task: hand-over
    size: 0.06611363404421372
    facing_deg: 172.84762758023274
    height: null
    tilt_deg: 19.841916467453686
- id: o3
  type: cup-red
  at:
  - 0.6804745401145603
  - -0.13891877844034597
  yaw_deg: -3.736701164216477
  pictogram:
    task: hand-over
    size: 0.0532564632485593
    facing_deg: 154.50255054746572
    height: null
    tilt_deg: 1.9501660236046936
- id: o4
  type: lamp
  at:
  - 0.8730090752919475
  - -0.29318030099989745
  yaw_deg: -24.661733873838013
  pictogram:
    task: switch-light
    size: 0.05040969759294691
    facing_deg: 161.00032550262375
    height: null
    tilt_deg: 4.424808735506409
