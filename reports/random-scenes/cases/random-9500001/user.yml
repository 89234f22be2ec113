table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 3.2772762191811644
  - 4.733843427706126
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 218
      - 147
      - 74
      accent:
      - 94
      - 201
      - 178
      text: null
      seed: 2822895928703644819
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 24
      - 184
      - 201
      accent:
      - 68
      - 167
      - 115
      text: null
      seed: 28916443756252006
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.45529925666707893
  diffuse: 0.8231379323049831
  direction:
  - 0.037196878594554006
  - -0.3725255309950519
  - -1.0
  gain: 0.9343677363238883
objects:
- id: o0
  type: bottle-water
  at:
  - 0.5337291575407157
  - 0.3206079043224489
  yaw_deg: 11.352268216978842
  pictogram: null
- id: o1
  type: spoon
  at:
  - 0.8220314550732517
  - -0.17330358939123156
  yaw_deg: -25.708131965262325
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.4117889557757144
  - 0.05278845987108349
  yaw_deg: -9.985595087553286
  pictogram:
    task: pick
    size: 0.04077161958346748
    facing_deg: 171.64107280737346
    height: null
    tilt_deg: 16.91478918062576
