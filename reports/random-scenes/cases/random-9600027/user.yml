table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 101
      - 148
      - 180
      accent:
      - 43
      - 121
      - 189
      text: null
      seed: 466265162508235309
  repeat:
  - 8.594666151597933
  - 12.414517774530347
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 149
      - 184
      - 186
      accent:
      - 84
      - 80
      - 117
      text: null
      seed: 4353045633779931864
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 151
      - 23
      - 44
      accent:
      - 93
      - 153
      - 175
      text: null
      seed: 2649070363220595985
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
  ambient: 0.3474064013835549
  diffuse: 0.49377555996631534
  direction:
  - -0.771115109870496
  - -0.29106874709606323
  - -1.0
  gain: 0.736032444260915
objects:
- id: o0
  type: bottle-water
  at:
  - 0.43348296536303105
  - 0.18354900517362369
  yaw_deg: 1.280412743548716
  pictogram:
    task: hand-over
    size: 0.05053369212077368
    facing_deg: 174.54910440630687
    height: null
    tilt_deg: 17.702452467949943
- id: o1
  type: mug-blue
  at:
  - 0.7566905680581876
  - -0.17087915518242838
  yaw_deg: 14.119904354569599
  pictogram:
    task: place
    size: 0.06183149313292631
    facing_deg: 213.22085650550724
    height: null
    tilt_deg: 4.388544084059802
- id: o2
  type: apple
  at:
  - 0.5558571535325317
  - -0.40367699674010415
  yaw_deg: -14.588223070187727
  pictogram: null
- id: o3
  type: book
  at:
  - 0.7443186830119451
  - 0.04457728043754772
  yaw_deg: 9.542476897445965
  pictogram:
    task: pick
    size: 0.05873576732342506
    facing_deg: 206.76682657412357
    height: null
    tilt_deg: 5.36144480214666
- id: o4
  type: bottle-water
  at:
  - 0.49689668216673416
  - -0.10089697016626675
  yaw_deg: 1.077160490914899
  pictogram: null
