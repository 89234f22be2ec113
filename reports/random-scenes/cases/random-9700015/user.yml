table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 8.089076659086546
  - 11.684221840902788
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
      kind: speckle
      base:
      - 55
      - 213
      - 194
      accent:
      - 212
      - 114
      - 47
      text: null
      seed: 10197490878156569262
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
  ambient: 0.4149632857498972
  diffuse: 0.3376735551230661
  direction:
  - 0.34332283946218256
  - -0.1840396295632687
  - -1.0
  gain: 1.025908906548938
objects:
- id: o0
  type: mug-blue
  at:
  - 0.4221893672914215
  - 0.3706775409097318
  yaw_deg: 27.817310358837332
  pictogram:
    task: pick
    size: 0.05525897497946039
    facing_deg: 193.39688801421835
    height: null
    tilt_deg: 17.223870666288647
- id: o1
  type: hairbrush
  at:
  - 0.7480912125829231
  - -0.14086406210329408
  yaw_deg: -23.663907296375296
  pictogram: null
- id: o2
  type: spoon
  at:
  - 0.4602438454252552
  - 0.1309728142993108
  yaw_deg: -26.685155448475303
  pictogram: null
- id: o3
  type: tea-box
  at:
  - 0.44955873330402263
  - -0.18700335270506355
  yaw_deg: -1.2871714672566839
  pictogram:
    task: hand-over
    size: 0.041808775855287084
    facing_deg: 149.48298448192972
    height: null
    tilt_deg: 6.893933812179562
- id: o4
  type: bottle-water
  at:
  - 0.7565037471984338
  - 0.03380101826575484
  yaw_deg: -3.249620057421243
  pictogram: null
