table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 113
      - 161
      - 157
      accent:
      - 230
      - 170
      - 73
      text: null
      seed: 3984630299312046771
  repeat:
  - 5.249125859869153
  - 7.582070686477666
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 158
      - 160
      - 65
      accent:
      - 180
      - 81
      - 200
      text: null
      seed: 12291297294158024818
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 87
      - 161
      - 145
      accent:
      - 58
      - 189
      - 43
      text: null
      seed: 1656314814013223730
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
  ambient: 0.3233880009944624
  diffuse: 0.6272119977509943
  direction:
  - 0.1013962246672232
  - -0.22681703038788725
  - -1.0
  gain: 1.0832424585474072
objects:
- id: o0
  type: mug-white
  at:
  - 0.5806399509355696
  - -0.24807204998531734
  yaw_deg: -29.09300159230493
  pictogram:
    task: hand-over
    size: 0.04069476717739694
    facing_deg: 170.269661655326
    height: null
    tilt_deg: 13.514555556238218
- id: o1
  type: apple
  at:
  - 0.721721591349047
  - 0.08699722544109943
  yaw_deg: -20.7058251048616
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.39363799283510326
  - 0.2541992515973574
  yaw_deg: 11.724904793153065
  pictogram:
    task: switch-light
    size: 0.05626090933823644
    facing_deg: 211.7506709326998
    height: null
    tilt_deg: 18.11331952906618
- id: o3
  type: spoon
  at:
  - 0.41522395237717413
  - -0.019098467779884932
  yaw_deg: 7.694446356460688
  pictogram:
    task: eat
    size: 0.04985873075753279
    facing_deg: 187.09461289643144
    height: null
    tilt_deg: 2.076354929476696
