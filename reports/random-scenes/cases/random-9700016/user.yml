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
      - 138
      - 38
      - 48
      accent:
      - 151
      - 152
      - 62
      text: null
      seed: 6269490075502406231
  repeat:
  - 6.216682904997496
  - 8.979653084996382
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 135
      - 134
      - 140
      accent:
      - 162
      - 217
      - 58
      text: null
      seed: 6375767897322943444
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
  ambient: 0.5770484563097787
  diffuse: 0.8423430807369875
  direction:
  - -0.40035120260306734
  - -0.529378933388879
  - -1.0
  gain: 1.068586762013901
objects:
- id: o0
  type: apple
  at:
  - 0.384532024516433
  - 0.4123759545565653
  yaw_deg: -21.089169241316135
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.43239655985805003
  - -0.1624180849493708
  yaw_deg: -19.730845998111764
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.6419982011653046
  - 0.3744538854608296
  yaw_deg: 11.23557897825765
  pictogram:
    task: pick
    size: 0.065600056423659
    facing_deg: 177.08620693520166
    height: null
    tilt_deg: 8.713180671207628
