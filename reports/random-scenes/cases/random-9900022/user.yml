table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 3.7068773170085123
  - 5.354378346790074
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 202
      - 221
      - 71
      accent:
      - 146
      - 162
      - 38
      text: null
      seed: 1978201654059617123
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.39968832255366704
  diffuse: 0.4178445886485572
  direction:
  - 0.424457796399889
  - -0.34950599877651034
  - -1.0
  gain: 0.6059214486391065
objects:
- id: o0
  type: book
  at:
  - 0.37681856022061033
  - -0.09361086028360606
  yaw_deg: 13.930656962827136
  pictogram:
    task: place
    size: 0.0563902217651133
    facing_deg: 207.01849595351302
    height: null
    tilt_deg: 17.86087214180267
- id: o1
  type: mug-blue
  at:
  - 0.804908938158652
  - 0.31956851662701563
  yaw_deg: 16.42155186432256
  pictogram:
    task: place
    size: 0.06035711508552815
    facing_deg: 189.00803482269038
    height: null
    tilt_deg: 9.20449879061981
- id: o2
  type: book
  at:
  - 0.38277972039846075
  - 0.08297887797228994
  yaw_deg: -16.997768359592882
  pictogram:
    task: hand-over
    size: 0.05202755988492495
    facing_deg: 205.61059444077569
    height: null
    tilt_deg: 15.41099138939327
- id: o3
  type: plate
  at:
  - 0.5682899933473434
  - 0.3809683218925868
  yaw_deg: -20.43625314489703
  pictogram:
    task: eat
    size: 0.047439571768908874
    facing_deg: 156.6181007682215
    height: null
    tilt_deg: 19.365055732985745
- id: o4
  type: cup-red
  at:
  - 0.35940978440325494
  - 0.4559741422781535
  yaw_deg: 29.665897929682025
  pictogram:
    task: drink
    size: 0.041423821465029716
    facing_deg: 170.19046271569692
    height: null
    tilt_deg: 9.521081758964378
- id: o5
  type: spoon
  at:
  - 0.7360633584754288
  - -0.3618159315019262
  yaw_deg: 5.305581979553544
  pictogram: null
- id: o6
  type: apple
  at:
  - 0.5470165428769714
  - -0.2245465687729945
  yaw_deg: 3.081181314945802
  pictogram: null
