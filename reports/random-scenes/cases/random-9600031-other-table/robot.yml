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
  - 3.274815243137221
  - 4.7302886845315415
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:gravel.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 47
      - 114
      - 88
      accent:
      - 159
      - 214
      - 113
      text: null
      seed: 13077203482795425468
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5674854052825686
  diffuse: 0.28807908459463344
  direction:
  - -0.6798555833775727
  - 0.47102983028455525
  - -1.0
  gain: 1.2980978877891454
objects:
- id: o0
  type: mug-white
  at:
  - 0.9048948329343065
  - -0.43551542735596327
  yaw_deg: -24.668849734985496
  pictogram:
    task: brush
    size: 0.04014653250968171
    facing_deg: 174.13474057644248
    height: null
    tilt_deg: 0.49224580836496834
- id: o1
  type: cup-red
  at:
  - 0.33581948386411214
  - -0.08919850832184767
  yaw_deg: -17.587708320540038
  pictogram:
    task: switch-light
    size: 0.054288896763166034
    facing_deg: 152.97549351325227
    height: null
    tilt_deg: 15.544251636050653
- id: o2
  type: spoon
  at:
  - 0.5775396875851664
  - -0.40422732431420505
  yaw_deg: -0.9764274365882031
  pictogram:
    task: scratch
    size: 0.06559429657708957
    facing_deg: 212.49266286872648
    height: null
    tilt_deg: 2.1340030779626185
- id: o3
  type: tea-box
  at:
  - 0.7855382094783134
  - 0.3998597186068962
  yaw_deg: 11.508458594289252
  pictogram:
    task: place
    size: 0.058473105919364526
    facing_deg: 191.26463249519054
    height: null
    tilt_deg: 2.7755518150167235
- id: o4
  type: hairbrush
  at:
  - 0.5951116430778749
  - -0.08134218333684982
  yaw_deg: -15.035678530010873
  pictogram:
    task: switch-light
    size: 0.04985278713327262
    facing_deg: 175.4699790220067
    height: null
    tilt_deg: 7.930660637190119
- id: o5
  type: cup-red
  at:
  - 0.399019244365866
  - 0.32487096788868075
  yaw_deg: -28.312825275856106
  pictogram:
    task: scratch
    size: 0.06493091360260303
    facing_deg: 175.63397803619313
    height: null
    tilt_deg: 2.12460550804328
- id: o6
  type: spoon
  at:
  - 0.5277588148099958
  - 0.10719805993106127
  yaw_deg: 12.835969706755193
  pictogram:
    task: fill-cup
    size: 0.06900548233752449
    facing_deg: 145.04597161208613
    height: null
    tilt_deg: 6.3703496905817225
- id: o7
  type: bottle-water
  at:
  - 0.33540891072887175
  - -0.30531559679141473
  yaw_deg: -5.744487532944447
  pictogram:
    task: eat
    size: 0.054534615852652055
    facing_deg: 214.59585078207604
    height: null
    tilt_deg: 4.119446553093202
