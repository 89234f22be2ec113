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
      - 142
      - 196
      - 187
      accent:
      - 206
      - 21
      - 156
      text: null
      seed: 4143201355758908018
  repeat:
  - 2.3167287598753017
  - 3.346385986486547
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 165
      - 72
      - 119
      accent:
      - 198
      - 104
      - 35
      text: null
      seed: 18327410245657062181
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
  ambient: 0.3913205156803998
  diffuse: 0.7221890197208225
  direction:
  - -0.5302233765305047
  - -0.19096313128729325
  - -1.0
  gain: 0.9266439679424622
objects:
- id: o0
  type: apple
  at:
  - 0.7210988985433195
  - -0.2796993169931673
  yaw_deg: 23.126860989829353
  pictogram: null
- id: o1
  type: bottle-juice
  at:
  - 0.8529887827735468
  - -0.17394891794498013
  yaw_deg: 9.31157232373861
  pictogram:
    task: hand-over
    size: 0.047760848857463914
    facing_deg: 178.86159068520135
    height: null
    tilt_deg: 4.229426611207208
- id: o2
  type: lamp
  at:
  - 0.766377085099225
  - 0.2931485729964613
  yaw_deg: -25.75980318350257
  pictogram:
    task: switch-light
    size: 0.06773716646539202
    facing_deg: 199.33898522853468
    height: null
    tilt_deg: 18.10797740319503
- id: o3
  type: plate
  at:
  - 0.4055211436328541
  - 0.34325441909745846
  yaw_deg: -8.741249071127193
  pictogram:
    task: eat
    size: 0.06074338910072435
    facing_deg: 150.13600468091653
    height: null
    tilt_deg: 9.695409850520548
- id: o4
  type: mug-blue
  at:
  - 0.9034018875866165
  - -0.41722942968516413
  yaw_deg: 13.983684007427016
  pictogram: null
- id: o5
  type: book
  at:
  - 0.5211802582600169
  - -0.12403953117135874
  yaw_deg: 21.64837539171618
  pictogram: null
