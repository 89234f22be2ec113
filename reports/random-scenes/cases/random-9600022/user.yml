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
      - 143
      - 39
      - 203
      accent:
      - 186
      - 126
      - 75
      text: null
      seed: 17915909778758381687
  repeat:
  - 9.131737995451338
  - 13.190288215651933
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
      kind: stripes
      base:
      - 84
      - 246
      - 182
      accent:
      - 23
      - 92
      - 98
      text: null
      seed: 12745012776373665637
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3063473333530353
  diffuse: 0.6917722430821842
  direction:
  - 0.18852235278452656
  - -0.3076448604521925
  - -1.0
  gain: 0.747727655160656
objects:
- id: o0
  type: cup-red
  at:
  - 0.7089603015840915
  - -0.17873680190247648
  yaw_deg: 21.399442520111243
  pictogram:
    task: place
    size: 0.04672319123833894
    facing_deg: 158.01856272722176
    height: null
    tilt_deg: 12.442027547634812
- id: o1
  type: fork
  at:
  - 0.3762767330792594
  - 0.189056712026874
  yaw_deg: 6.657196746625452
  pictogram:
    task: eat
    size: 0.06736284246369126
    facing_deg: 187.59952129904707
    height: null
    tilt_deg: 5.721836180064894
- id: o2
  type: bottle-juice
  at:
  - 0.4621749248349511
  - -0.1274839832548389
  yaw_deg: -19.65981198688337
  pictogram:
    task: place
    size: 0.05327227177568973
    facing_deg: 206.05029935664817
    height: null
    tilt_deg: 18.99185961365881
- id: o3
  type: bottle-water
  at:
  - 0.913583754821149
  - 0.051606452078439086
  yaw_deg: -23.202039024972496
  pictogram: null
