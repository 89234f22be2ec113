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
  - 2.3156241569165577
  - 3.344790448879472
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 134
      - 67
      - 103
      accent:
      - 70
      - 113
      - 187
      text: null
      seed: 8938098737128229301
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
  ambient: 0.704194618474136
  diffuse: 0.5047945663909921
  direction:
  - -0.37345042964463676
  - -0.7837384753727665
  - -1.0
  gain: 0.6288353247901254
objects:
- id: o0
  type: plate
  at:
  - 0.8885272173677982
  - 0.2515709617976244
  yaw_deg: -17.280223049901778
  pictogram:
    task: eat
    size: 0.05498301320590313
    facing_deg: 197.00385239341495
    height: null
    tilt_deg: 16.944016778669067
- id: o1
  type: apple
  at:
  - 0.6839592622622682
  - 0.204076871756054
  yaw_deg: -9.90809529812578
  pictogram: null
- id: o2
  type: plate
  at:
  - 0.6875369762659773
  - 0.38532465250619463
  yaw_deg: -6.7705916884514075
  pictogram: null
