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
  - 3.2422076119018985
  - 4.683188772747187
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 76
      - 229
      - 103
      accent:
      - 120
      - 192
      - 214
      text: null
      seed: 15226343527545792910
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4101530949568699
  diffuse: 0.5086359217933878
  direction:
  - -0.7490368435423207
  - 0.5436956616879265
  - -1.0
  gain: 0.7563050534669261
objects:
- id: o0
  type: mug-white
  at:
  - 0.48729669417095633
  - -0.02406741190819366
  yaw_deg: 15.096371324224847
  pictogram:
    task: place
    size: 0.04934092338975206
    facing_deg: 209.70777001499306
    height: null
    tilt_deg: 19.046007280620024
- id: o1
  type: bottle-juice
  at:
  - 0.5252655591529755
  - 0.240598189301358
  yaw_deg: -15.993273566494462
  pictogram:
    task: place
    size: 0.0483197001717814
    facing_deg: 207.7951917014303
    height: null
    tilt_deg: 15.802147916279372
- id: o2
  type: bottle-juice
  at:
  - 0.8951886519202341
  - 0.15215654772403842
  yaw_deg: 8.46351688417171
  pictogram:
    task: hand-over
    size: 0.0529521579803297
    facing_deg: 193.52885659007055
    height: null
    tilt_deg: 1.7159562057190092
- id: o3
  type: lamp
  at:
  - 0.3661737833324268
  - 0.39801323843291386
  yaw_deg: -2.3481639264097467
  pictogram:
    task: switch-light
    size: 0.057689432473949795
    facing_deg: 181.35780266558203
    height: null
    tilt_deg: 17.048747332739413
- id: o4
  type: spoon
  at:
  - 0.6657100908383916
  - -0.16721804486507127
  yaw_deg: 29.51520184772425
  pictogram: null
- id: o5
  type: book
  at:
  - 0.6119983507862519
  - -0.3627063465419118
  yaw_deg: -24.440282076307632
  pictogram:
    task: pick
    size: 0.06531770865310453
    facing_deg: 180.6565276574199
    height: null
    tilt_deg: 6.149308184406821
- id: o6
  type: tea-box
  at:
  - 0.6069853127870635
  - 0.452476560509135
  yaw_deg: -0.731502933989276
  pictogram: null
- id: o7
  type: lamp
  at:
  - 0.3672473355912479
  - -0.3819288586401355
  yaw_deg: 18.78510771742605
  pictogram:
    task: switch-light
    size: 0.06486054838070464
    facing_deg: 155.11119871253027
    height: null
    tilt_deg: 7.851251971041173
