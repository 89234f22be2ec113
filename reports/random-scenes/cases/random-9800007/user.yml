table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 9.573614884625556
  - 13.828554833348026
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
      kind: wood
      base:
      - 199
      - 79
      - 222
      accent:
      - 122
      - 206
      - 21
      text: null
      seed: 8908110012369525795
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
  ambient: 0.3551726398971687
  diffuse: 0.5512408417316101
  direction:
  - -0.3083297243306564
  - 0.67730321370207
  - -1.0
  gain: 1.1249491422278401
objects:
- id: o0
  type: mug-blue
  at:
  - 0.542779792940286
  - -0.42801873847847416
  yaw_deg: -7.2284947187715005
  pictogram:
    task: pick
    size: 0.041116157732841406
    facing_deg: 147.28083291910036
    height: null
    tilt_deg: 8.438178915796893
- id: o1
  type: book
  at:
  - 0.46694440880190363
  - 0.3737078889456196
  yaw_deg: -22.75987493476627
  pictogram:
    task: hand-over
    size: 0.05033663554170309
    facing_deg: 167.87510361295315
    height: null
    tilt_deg: 19.76935726117668
- id: o2
  type: cup-red
  at:
  - 0.6441649148733938
  - 0.3761836949093187
  yaw_deg: 17.22528296849618
  pictogram:
    task: pick
    size: 0.04081064824029971
    facing_deg: 156.25952207909694
    height: null
    tilt_deg: 9.902859919169957
- id: o3
  type: apple
  at:
  - 0.9014064542918958
  - -0.17631649256279955
  yaw_deg: 20.747648547139555
  pictogram: null
- id: o4
  type: mug-white
  at:
  - 0.469024698417385
  - -0.11428664363685717
  yaw_deg: -1.678444184726974
  pictogram:
    task: hand-over
    size: 0.0467529988578553
    facing_deg: 200.17607275685714
    height: null
    tilt_deg: 2.622133957326662
