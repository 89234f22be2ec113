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
  - 9.500295094496067
  - 13.722648469827652
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 124
      - 182
      - 233
      accent:
      - 150
      - 80
      - 242
      text: null
      seed: 13581868676167900394
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.4106494967811005
  diffuse: 0.42519754204140325
  direction:
  - 0.2615531000336262
  - 0.5346160535968534
  - -1.0
  gain: 0.9778706355025474
objects:
- id: o0
  type: spoon
  at:
  - 0.5282023535034078
  - -0.3011378881434551
  yaw_deg: 5.220152103901569
  pictogram: null
- id: o1
  type: lamp
  at:
  - 0.3656078941517722
  - -0.3213525438219928
  yaw_deg: -21.690445690753847
  pictogram:
    task: switch-light
    size: 0.051662330434225544
    facing_deg: 198.96804606474026
    height: null
    tilt_deg: 5.457774022401591
- id: o2
  type: tea-box
  at:
  - 0.7880055689956749
  - -0.005149669105665122
  yaw_deg: 27.05553061216682
  pictogram:
    task: hand-over
    size: 0.048064616117349364
    facing_deg: 194.44696254014835
    height: null
    tilt_deg: 14.86561730390302
- id: o3
  type: bottle-juice
  at:
  - 0.705962250213476
  - -0.4031218561082815
  yaw_deg: 18.17706897715808
  pictogram: null
- id: o4
  type: cup-red
  at:
  - 0.5725703882276456
  - 0.15399823412339791
  yaw_deg: 5.9501597354148785
  pictogram: null
