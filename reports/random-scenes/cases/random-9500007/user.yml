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
  - 5.791231905281066
  - 8.365112752072651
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
      - 31
      - 90
      - 135
      accent:
      - 93
      - 170
      - 201
      text: null
      seed: 11202189680200299973
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4012562959446776
  diffuse: 0.8330293150304503
  direction:
  - 0.08156432230976951
  - 0.22759039180798046
  - -1.0
  gain: 0.8130043079737436
objects:
- id: o0
  type: cup-red
  at:
  - 0.7767428408431525
  - 0.11141005978792702
  yaw_deg: 5.25196351087498
  pictogram:
    task: pick
    size: 0.06583232462531646
    facing_deg: 185.9690312305523
    height: null
    tilt_deg: 12.353308473235236
- id: o1
  type: mug-white
  at:
  - 0.5215166424065361
  - -0.4022277480481884
  yaw_deg: 27.32467079678488
  pictogram:
    task: pick
    size: 0.044571519821731936
    facing_deg: 195.26425967161035
    height: null
    tilt_deg: 7.032269135137401
- id: o2
  type: bottle-water
  at:
  - 0.8216952667217255
  - -0.1797542576055987
  yaw_deg: 23.318225809910643
  pictogram:
    task: hand-over
    size: 0.04349576980865167
    facing_deg: 169.8610158556926
    height: null
    tilt_deg: 14.24212863183099
- id: o3
  type: lamp
  at:
  - 0.35990274100002306
  - 0.09010589716810431
  yaw_deg: -11.531749955898611
  pictogram: null
- id: o4
  type: hairbrush
  at:
  - 0.7509942892102972
  - 0.437608776843287
  yaw_deg: 29.897853612025095
  pictogram:
    task: brush
    size: 0.06591194160672825
    facing_deg: 198.51679202356652
    height: null
    tilt_deg: 7.480275372375469
- id: o5
  type: hairbrush
  at:
  - 0.5713713608722595
  - 0.2736878146728549
  yaw_deg: -25.95469796142149
  pictogram: null
- id: o6
  type: spoon
  at:
  - 0.5915079748336736
  - -0.21513785632387208
  yaw_deg: 8.477958348713656
  pictogram: null
- id: o7
  type: book
  at:
  - 0.5450552195280652
  - 0.01686271480670376
  yaw_deg: 6.498346253612226
  pictogram:
    task: place
    size: 0.052968406415606864
    facing_deg: 148.2022110621312
    height: null
    tilt_deg: 11.82369200833488
