table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: speckle
      base:
      - 164
      - 98
      - 185
      accent:
      - 176
      - 208
      - 122
      text: null
      seed: 3549086120011773309
  repeat:
  - 8.179157902785354
  - 11.814339192912179
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 49
      - 146
      - 120
      accent:
      - 187
      - 114
      - 90
      text: null
      seed: 4549932395130974892
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 194
      - 126
      - 31
      accent:
      - 125
      - 185
      - 58
      text: null
      seed: 11714349123218802863
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4901759934933601
  diffuse: 0.5789207251663071
  direction:
  - 0.6071991452157228
  - -0.20467283870172115
  - -1.0
  gain: 0.7698130732430885
objects:
- id: o0
  type: hairbrush
  at:
  - 0.502827923965528
  - -0.10209912461381761
  yaw_deg: -7.567425736172542
  pictogram:
    task: scratch
    size: 0.06049572069642934
    facing_deg: 212.6516724139857
    height: null
    tilt_deg: 11.623639163081334
- id: o1
  type: spoon
  at:
  - 0.5928399163043062
  - 0.21988750090845752
  yaw_deg: 13.233965742125648
  pictogram:
    task: eat
    size: 0.049540457814698874
    facing_deg: 201.63706155540427
    height: null
    tilt_deg: 7.056560200506392
- id: o2
  type: cup-red
  at:
  - 0.7751936858644036
  - 0.358465192701574
  yaw_deg: 7.518715227010418
  pictogram:
    task: hand-over
    size: 0.06193369808545279
    facing_deg: 149.0799966767484
    height: null
    tilt_deg: 15.535306548807712
- id: o3
  type: spoon
  at:
  - 0.7960908480461261
  - 0.18103021053747234
  yaw_deg: 9.974160809006435
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.8513634053477747
  - -0.19254954353789144
  yaw_deg: -24.971853090475754
  pictogram:
    task: place
    size: 0.04049563506967981
    facing_deg: 187.07774191021224
    height: null
    tilt_deg: 2.279785689867322
