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
  - 2.2295599635372767
  - 3.2204755028871777
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 84
      - 77
      - 158
      accent:
      - 124
      - 196
      - 249
      text: null
      seed: 797970449848887037
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.5826463670457281
  diffuse: 0.4274373839018247
  direction:
  - -0.30872720461895364
  - -0.7138679183783264
  - -1.0
  gain: 0.6278120542013657
objects:
- id: o0
  type: book
  at:
  - 0.9085692548411237
  - 0.44179420136071124
  yaw_deg: 10.458228034241323
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.42998119950307157
  - -0.2076176070758547
  yaw_deg: 25.671498873087643
  pictogram:
    task: brush
    size: 0.044745490261746526
    facing_deg: 150.52095108795538
    height: null
    tilt_deg: 14.269514426063692
- id: o2
  type: mug-blue
  at:
  - 0.6520638562336414
  - -0.17490579066866563
  yaw_deg: -18.66770458376616
  pictogram:
    task: place
    size: 0.060407349877299024
    facing_deg: 192.61610496638636
    height: null
    tilt_deg: 12.236781747780325
- id: o3
  type: cup-red
  at:
  - 0.5350627575120716
  - 0.061641282074661866
  yaw_deg: 22.688058229183298
  pictogram:
    task: pick
    size: 0.06029582613435536
    facing_deg: 210.79004272662795
    height: null
    tilt_deg: 15.732455920688619
- id: o4
  type: plate
  at:
  - 0.483450476139795
  - 0.2223382503492662
  yaw_deg: 18.22252771286187
  pictogram:
    task: pick
    size: 0.048853783332883864
    facing_deg: 198.5319733309141
    height: null
    tilt_deg: 3.6874813008198526
