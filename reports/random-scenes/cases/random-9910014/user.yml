table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 9.881099783222497
  - 14.272699686876942
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 185
      - 214
      - 117
      accent:
      - 164
      - 246
      - 156
      text: null
      seed: 9244771685188471201
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 200
      - 131
      - 106
      accent:
      - 187
      - 206
      - 170
      text: null
      seed: 3811740132852251690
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
  ambient: 0.4626601866261849
  diffuse: 0.5530002011620534
  direction:
  - 0.7275230010999614
  - 0.3429818254928161
  - -1.0
  gain: 0.6404196175876616
objects:
- id: o0
  type: plate
  at:
  - 0.579524972827722
  - -0.3325487976399207
  yaw_deg: 14.94759630644554
  pictogram:
    task: eat
    size: 0.06755707279839968
    facing_deg: 208.7334809246802
    height: null
    tilt_deg: 0.72059784094614
- id: o1
  type: cup-red
  at:
  - 0.6474405991581519
  - 0.011416277501510308
  yaw_deg: -4.374843118365494
  pictogram:
    task: drink
    size: 0.06280867150175552
    facing_deg: 147.18930451115764
    height: null
    tilt_deg: 16.442553916672985
- id: o2
  type: hairbrush
  at:
  - 0.6506622854912958
  - 0.3769107435482022
  yaw_deg: -27.22001623786271
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.4592966756106146
  - 0.13000845250762075
  yaw_deg: 29.327278996509058
  pictogram: null
