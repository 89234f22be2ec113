table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 6.263750483940976
  - 9.047639587914743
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
      kind: checks
      base:
      - 116
      - 138
      - 236
      accent:
      - 237
      - 141
      - 97
      text: null
      seed: 12034346240274246691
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
  ambient: 0.2919334088360108
  diffuse: 0.5520568674946791
  direction:
  - 0.5717118830149077
  - -0.5136833802689427
  - -1.0
  gain: 0.4578676589723071
objects:
- id: o0
  type: hairbrush
  at:
  - 0.5070200393942613
  - 0.04466865556954103
  yaw_deg: -13.408371303368256
  pictogram:
    task: brush
    size: 0.050039235839985874
    facing_deg: 208.73333432295564
    height: null
    tilt_deg: 2.5905427288220206
- id: o1
  type: apple
  at:
  - 0.8948156006153826
  - -0.027451611646143893
  yaw_deg: -0.4789819208410364
  pictogram: null
- id: o2
  type: tea-box
  at:
  - 0.3493437204637095
  - -0.18341310484392742
  yaw_deg: -21.473007992029412
  pictogram:
    task: pick
    size: 0.053609176922285076
    facing_deg: 180.82994810930077
    height: null
    tilt_deg: 2.548122781284188
- id: o3
  type: mug-white
  at:
  - 0.6399742565838603
  - 0.4016206862796775
  yaw_deg: 0.11514333898728779
  pictogram:
    task: hand-over
    size: 0.04994341855495423
    facing_deg: 152.73838369254523
    height: null
    tilt_deg: 15.792891045433898
- id: o4
  type: mug-blue
  at:
  - 0.37253067352256974
  - -0.45535961596988517
  yaw_deg: -26.143630107583263
  pictogram:
    task: hand-over
    size: 0.0680531433325122
    facing_deg: 189.9278937246633
    height: null
    tilt_deg: 16.869718388184545
- id: o5
  type: hairbrush
  at:
  - 0.8528564740557694
  - 0.18301296982490972
  yaw_deg: 2.3838313064566563
  pictogram: null
- id: o6
  type: hairbrush
  at:
  - 0.5557260415370912
  - -0.24369139850472973
  yaw_deg: 10.309551782997566
  pictogram:
    task: place
    size: 0.05311973121261542
    facing_deg: 153.20733056830883
    height: null
    tilt_deg: 4.495501742143806
