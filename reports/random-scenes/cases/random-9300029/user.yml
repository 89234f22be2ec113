table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 47
      - 197
      - 88
      accent:
      - 199
      - 105
      - 98
      text: null
      seed: 15233952576767940567
  repeat:
  - 2.391108008835685
  - 3.4538226794293228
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
      - 77
      - 63
      - 58
      accent:
      - 125
      - 53
      - 145
      text: null
      seed: 13688692046674694786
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
  ambient: 0.46664042008007023
  diffuse: 0.6372665678092555
  direction:
  - 0.7936919426879852
  - 0.42683813606213983
  - -1.0
  gain: 0.6816965378663887
objects:
- id: o0
  type: apple
  at:
  - 0.6050804086257399
  - -0.3847070646695867
  yaw_deg: -24.07452969438349
  pictogram:
    task: fill-cup
    size: 0.059948590548954024
    facing_deg: 203.85595547444987
    height: null
    tilt_deg: 5.252613193807005
- id: o1
  type: lamp
  at:
  - 0.9042635504833475
  - -0.34076532729248865
  yaw_deg: 28.5534526777719
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.892174285346037
  - 0.22239223013552467
  yaw_deg: 15.768490172810473
  pictogram:
    task: pick
    size: 0.06869436836418712
    facing_deg: 195.83816390894606
    height: null
    tilt_deg: 11.674824292811481
- id: o3
  type: hairbrush
  at:
  - 0.8271553358794482
  - 0.4005460454946439
  yaw_deg: 28.691047395258934
  pictogram:
    task: hand-over
    size: 0.04746451996209528
    facing_deg: 206.31749276581183
    height: null
    tilt_deg: 1.1119533850490537
- id: o4
  type: bottle-juice
  at:
  - 0.6792020916956812
  - 0.05826571702456365
  yaw_deg: 5.034132405309869
  pictogram: null
- id: o5
  type: fork
  at:
  - 0.7569681804073921
  - -0.09502405480166227
  yaw_deg: 27.343681954260866
  pictogram:
    task: place
    size: 0.06729756357317437
    facing_deg: 172.84704427777606
    height: null
    tilt_deg: 1.4902917412205552
- id: o6
  type: cup-red
  at:
  - 0.3558915807670587
  - 0.17243091482446335
  yaw_deg: 28.4525661449725
  pictogram: null
- id: o7
  type: fork
  at:
  - 0.5184799098617344
  - -0.0919266227837913
  yaw_deg: -13.770429963000407
  pictogram: null
