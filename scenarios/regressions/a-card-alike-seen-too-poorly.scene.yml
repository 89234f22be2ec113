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
      - 59
      - 36
      - 95
      accent:
      - 63
      - 80
      - 140
      text: null
      seed: 15122419408570771243
  repeat:
  - 9.757933549911437
  - 14.094792905427632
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
      - 113
      - 114
      - 130
      accent:
      - 109
      - 145
      - 37
      text: null
      seed: 14481398830450904399
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.46340499582800926
  diffuse: 0.42512452422900165
  direction:
  - 0.7952723535783464
  - 0.4845510756627396
  - -1.0
  gain: 1.4777339636968845
objects:
- id: o0
  type: fork
  at:
  - 0.8565954872950666
  - 0.3400787166776469
  yaw_deg: 12.680389696252512
  pictogram:
    task: pick
    size: 0.05219358727041923
    facing_deg: 178.40829712707176
    height: null
    tilt_deg: 17.456944611019555
- id: o1
  type: apple
  at:
  - 0.3444234105455755
  - -0.1657314540856122
  yaw_deg: -23.068141059320002
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.6535437448975838
  - -0.43359550479397807
  yaw_deg: 25.32133353072131
  pictogram: null
- id: o3
  type: book
  at:
  - 0.5088715949206069
  - 0.27035731628351733
  yaw_deg: 14.516510278510182
  pictogram:
    task: place
    size: 0.04412813619791646
    facing_deg: 208.43687902613794
    height: null
    tilt_deg: 15.76565515893245
- id: o4
  type: tea-box
  at:
  - 0.735727404048438
  - -0.08091251692725998
  yaw_deg: -20.080955332795284
  pictogram:
    task: pick
    size: 0.060071327239387885
    facing_deg: 186.69215001363747
    height: null
    tilt_deg: 7.979372462817138
- id: o5
  type: tea-box
  at:
  - 0.48168355391806433
  - -0.452048102643849
  yaw_deg: 29.816539617566768
  pictogram: null
- id: o6
  type: mug-blue
  at:
  - 0.3428435121629358
  - 0.0819247763531025
  yaw_deg: 21.785831707363094
  pictogram:
    task: pick
    size: 0.06120495187436022
    facing_deg: 181.54313867387498
    height: null
    tilt_deg: 16.927896434075475
- id: o7
  type: hairbrush
  at:
  - 0.5248044962417308
  - -0.11156884876563278
  yaw_deg: -19.385459723083617
  pictogram:
    task: place
    size: 0.05383620032510128
    facing_deg: 151.52412962341847
    height: null
    tilt_deg: 11.48557544128158
