table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 4.971867293518127
  - 7.181586090637294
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
      kind: speckle
      base:
      - 134
      - 23
      - 96
      accent:
      - 110
      - 203
      - 70
      text: null
      seed: 1018539860419959571
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.567125878632386
  diffuse: 0.2931299566575399
  direction:
  - -0.1732120583610648
  - 0.7564093853911176
  - -1.0
  gain: 1.0797314407162704
objects:
- id: o0
  type: plate
  at:
  - 0.9113903667844412
  - 0.4382878994057185
  yaw_deg: 9.140835390441225
  pictogram:
    task: brush
    size: 0.055860526843006096
    facing_deg: 169.48109198628958
    height: null
    tilt_deg: 9.490463528445865
- id: o1
  type: bottle-water
  at:
  - 0.5571601809564222
  - -0.4272984671842817
  yaw_deg: 15.02512371977916
  pictogram:
    task: place
    size: 0.052257680541796046
    facing_deg: 179.79744871264614
    height: null
    tilt_deg: 5.389038264026356
- id: o2
  type: cup-red
  at:
  - 0.3489833398856798
  - 0.45297062795466697
  yaw_deg: -1.723546256585582
  pictogram:
    task: fill-cup
    size: 0.06936799175907768
    facing_deg: 189.92588347390955
    height: null
    tilt_deg: 6.858048500013156
- id: o3
  type: bottle-water
  at:
  - 0.4983911802863745
  - -0.20774255510226947
  yaw_deg: -3.8933918529880884
  pictogram:
    task: fill-cup
    size: 0.05409846923225521
    facing_deg: 183.00511768859673
    height: null
    tilt_deg: 17.15452685723184
- id: o4
  type: fork
  at:
  - 0.5538858872605478
  - 0.3731818130072956
  yaw_deg: -0.7421299724167483
  pictogram:
    task: hand-over
    size: 0.06403871246075689
    facing_deg: 160.43566968194907
    height: null
    tilt_deg: 10.484590212041184
- id: o5
  type: tea-box
  at:
  - 0.6228099401583346
  - 0.19049438582308023
  yaw_deg: -23.804215919965415
  pictogram:
    task: place
    size: 0.05815460117774934
    facing_deg: 160.3212182603155
    height: null
    tilt_deg: 2.673689069037306
- id: o6
  type: plate
  at:
  - 0.36219735295063915
  - 0.23353358707581037
  yaw_deg: -27.383338774355796
  pictogram:
    task: scratch
    size: 0.06363636738162616
    facing_deg: 191.39897562300592
    height: null
    tilt_deg: 8.282824172039497
- id: o7
  type: fork
  at:
  - 0.3760090218421803
  - -0.06661658230613195
  yaw_deg: 6.8468027154724425
  pictogram:
    task: switch-light
    size: 0.05762747977895801
    facing_deg: 146.16606492142915
    height: null
    tilt_deg: 16.257130382105093
