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
      - 36
      - 55
      - 102
      accent:
      - 54
      - 81
      - 78
      text: null
      seed: 3173347454775639257
  repeat:
  - 2.314386025017459
  - 3.3430020361363297
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 102
      - 224
      - 249
      accent:
      - 226
      - 56
      - 171
      text: null
      seed: 15331138345925175480
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5154755046010655
  diffuse: 0.4848840002112051
  direction:
  - -0.509400041463504
  - -0.24194276582216578
  - -1.0
  gain: 0.8958156323786816
objects:
- id: o0
  type: tea-box
  at:
  - 0.5344587919004531
  - 0.15485214502730127
  yaw_deg: 1.0962614802636281
  pictogram:
    task: pick
    size: 0.04829131101948751
    facing_deg: 191.69019180317252
    height: null
    tilt_deg: 17.938352074234597
- id: o1
  type: tea-box
  at:
  - 0.6612168930387833
  - 0.39621807514859475
  yaw_deg: -7.737400790287538
  pictogram:
    task: place
    size: 0.06226209162500807
    facing_deg: 168.7222576006058
    height: null
    tilt_deg: 16.812334302333074
- id: o2
  type: cup-red
  at:
  - 0.8905407038454708
  - 0.2614822737852384
  yaw_deg: 15.84173747929485
  pictogram:
    task: pick
    size: 0.04513843545305647
    facing_deg: 199.69195793328907
    height: null
    tilt_deg: 19.42958438623899
- id: o3
  type: mug-white
  at:
  - 0.5033612403206186
  - -0.4067980435994388
  yaw_deg: 13.696909458755265
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.3802536118635694
  - 0.3325817299124335
  yaw_deg: -11.78434779080763
  pictogram:
    task: scratch
    size: 0.04194879815407725
    facing_deg: 199.27130286130554
    height: null
    tilt_deg: 0.22783461160634122
