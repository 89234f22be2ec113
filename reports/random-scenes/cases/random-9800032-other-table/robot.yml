table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: wood
      base:
      - 204
      - 90
      - 236
      accent:
      - 132
      - 73
      - 79
      text: null
      seed: 7947348467640261375
  repeat:
  - 3.6625311562833236
  - 5.290322781298134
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
      - 198
      - 193
      - 128
      accent:
      - 196
      - 239
      - 86
      text: null
      seed: 12247096916872434159
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.44792761957165345
  diffuse: 0.5218142920086761
  direction:
  - -0.2413561030598228
  - 0.2917506246195427
  - -1.0
  gain: 1.2706180742900308
objects:
- id: o0
  type: apple
  at:
  - 0.8390302090208138
  - 0.2218306454211655
  yaw_deg: 0.14769628382813238
  pictogram:
    task: drink
    size: 0.06695956843327586
    facing_deg: 167.6562062773703
    height: null
    tilt_deg: 11.553036438912297
- id: o1
  type: fork
  at:
  - 0.5958272418977784
  - 0.24766014517977838
  yaw_deg: 7.084063076069242
  pictogram:
    task: switch-light
    size: 0.049894565722337844
    facing_deg: 213.54025109771172
    height: null
    tilt_deg: 17.13114371446665
- id: o2
  type: lamp
  at:
  - 0.33713390922529207
  - -0.1994180927858955
  yaw_deg: -14.459592938092797
  pictogram:
    task: switch-light
    size: 0.06075022099463377
    facing_deg: 194.02009618093456
    height: null
    tilt_deg: 2.1213003982925827
- id: o3
  type: bottle-water
  at:
  - 0.4411184448509875
  - -0.3613381714124264
  yaw_deg: -7.939119532799911
  pictogram:
    task: switch-light
    size: 0.0560119884170352
    facing_deg: 204.98430146470528
    height: null
    tilt_deg: 5.604099082230505
- id: o4
  type: plate
  at:
  - 0.9147943586701318
  - -0.08934682232690379
  yaw_deg: 1.3655022591752406
  pictogram:
    task: hand-over
    size: 0.05248683100574386
    facing_deg: 146.51590151492928
    height: null
    tilt_deg: 19.004341762389622
- id: o5
  type: tea-box
  at:
  - 0.6447385707537081
  - 0.03552708254578132
  yaw_deg: -7.7396335545954855
  pictogram:
    task: drink
    size: 0.06397312165250346
    facing_deg: 149.31832920013395
    height: null
    tilt_deg: 18.261119219701847
