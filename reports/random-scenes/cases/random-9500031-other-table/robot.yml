table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 64
      - 77
      - 195
      accent:
      - 158
      - 160
      - 112
      text: null
      seed: 545954932789397315
  repeat:
  - 3.640735397585882
  - 5.258840018735163
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 136
      - 38
      - 163
      accent:
      - 80
      - 240
      - 78
      text: null
      seed: 7244433108092215204
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 56
      - 200
      - 157
      accent:
      - 20
      - 106
      - 107
      text: null
      seed: 8610820457958772234
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3095083666587532
  diffuse: 0.44517516025338144
  direction:
  - 0.4716041555237471
  - 0.6027018093448806
  - -1.0
  gain: 1.0588089933647935
objects:
- id: o0
  type: apple
  at:
  - 0.34302915772904025
  - 0.01466151140226586
  yaw_deg: -24.920819191604217
  pictogram:
    task: eat
    size: 0.060771376155732526
    facing_deg: 163.82938323761297
    height: null
    tilt_deg: 16.692556743756374
- id: o1
  type: mug-blue
  at:
  - 0.391720554138739
  - 0.19693051993587984
  yaw_deg: -15.633589811648992
  pictogram:
    task: pick
    size: 0.05923094814967353
    facing_deg: 185.74393032183497
    height: null
    tilt_deg: 10.753577224631758
- id: o2
  type: cup-red
  at:
  - 0.8405000144281866
  - 0.058181818737491044
  yaw_deg: -8.354187636425998
  pictogram: null
