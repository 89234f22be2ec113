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
      - 223
      - 142
      - 147
      accent:
      - 223
      - 239
      - 206
      text: null
      seed: 11332109707140083992
  repeat:
  - 2.9975469314320122
  - 4.329790012068462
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
      kind: stripes
      base:
      - 86
      - 204
      - 222
      accent:
      - 48
      - 108
      - 51
      text: null
      seed: 3941192640531211857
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
  ambient: 0.6292552490953636
  diffuse: 0.3844314695632795
  direction:
  - -0.41274008243425836
  - -0.36795403031306617
  - -1.0
  gain: 0.6009077618253841
objects:
- id: o0
  type: mug-white
  at:
  - 0.811216528760017
  - 0.030747436106026173
  yaw_deg: 4.103058504228812
  pictogram:
    task: pick
    size: 0.051191426277225185
    facing_deg: 183.32857056012787
    height: null
    tilt_deg: 9.69095409157859
- id: o1
  type: apple
  at:
  - 0.6452941241211939
  - -0.372659396341273
  yaw_deg: 13.733800749457473
  pictogram: null
- id: o2
  type: fork
  at:
  - 0.5441883515634697
  - 0.30320332458630506
  yaw_deg: -11.091622165322018
  pictogram:
    task: pick
    size: 0.06953635687252724
    facing_deg: 168.32473833667282
    height: null
    tilt_deg: 0.7414476329185682
