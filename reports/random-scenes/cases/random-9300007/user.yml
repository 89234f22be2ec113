table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 8.900439974039354
  - 12.856191073612402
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
      kind: stripes
      base:
      - 52
      - 155
      - 34
      accent:
      - 130
      - 51
      - 133
      text: null
      seed: 5878312456072189011
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.578767173650532
  diffuse: 0.7933032885814564
  direction:
  - -0.27296280722860045
  - 0.749987467786287
  - -1.0
  gain: 1.1148441114437382
objects:
- id: o0
  type: tea-box
  at:
  - 0.8877084092621049
  - -0.0020420489504621385
  yaw_deg: 0.9411657734852419
  pictogram: null
- id: o1
  type: hairbrush
  at:
  - 0.5504492994420765
  - -0.26473896769031174
  yaw_deg: 22.093375323613266
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.528046792606106
  - 0.3005943575266674
  yaw_deg: 18.437866715062945
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.4102070496982668
  - 0.1680158870276877
  yaw_deg: 10.850890460751792
  pictogram: null
- id: o4
  type: lamp
  at:
  - 0.6734013585560145
  - 0.014415099641971364
  yaw_deg: -23.253997561675735
  pictogram: null
- id: o5
  type: fork
  at:
  - 0.33261298775944675
  - -0.07777819284971539
  yaw_deg: -2.509547497035051
  pictogram: null
- id: o6
  type: tea-box
  at:
  - 0.8847196300798607
  - 0.3887116175991661
  yaw_deg: 11.782675032932836
  pictogram:
    task: drink
    size: 0.053868288330251764
    facing_deg: 163.97289295064402
    height: null
    tilt_deg: 3.398394798757951
- id: o7
  type: cup-red
  at:
  - 0.8552615629179803
  - -0.3739399864818669
  yaw_deg: -2.2239107641952884
  pictogram:
    task: drink
    size: 0.06400070641812405
    facing_deg: 194.79511773253097
    height: null
    tilt_deg: 1.63508209586114
