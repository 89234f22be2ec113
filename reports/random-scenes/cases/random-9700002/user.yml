table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  repeat:
  - 7.935027517235085
  - 11.461706413784011
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 68
      - 132
      - 162
      accent:
      - 211
      - 81
      - 86
      text: null
      seed: 11868955985990953935
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 103
      - 32
      - 175
      accent:
      - 152
      - 143
      - 186
      text: null
      seed: 10636590893414569483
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
  ambient: 0.5204204636397738
  diffuse: 0.9012750060902783
  direction:
  - 0.19099267976177392
  - 0.56916313419432
  - -1.0
  gain: 0.8498711412255695
objects:
- id: o0
  type: bottle-juice
  at:
  - 0.71896143730599
  - -0.3818866715170886
  yaw_deg: 12.94394872739349
  pictogram:
    task: place
    size: 0.045094549137540636
    facing_deg: 207.87935797145784
    height: null
    tilt_deg: 18.857128675216252
- id: o1
  type: plate
  at:
  - 0.3813416908504672
  - -0.31515373664193386
  yaw_deg: 7.210162571212713
  pictogram:
    task: pick
    size: 0.05167098600223472
    facing_deg: 167.86917939842675
    height: null
    tilt_deg: 10.278619180220163
- id: o2
  type: cup-red
  at:
  - 0.8295690751564202
  - 0.37525811228521455
  yaw_deg: -8.741541696440134
  pictogram: null
- id: o3
  type: apple
  at:
  - 0.5504608232800225
  - -0.42877205645171323
  yaw_deg: -23.566962643321126
  pictogram: null
- id: o4
  type: book
  at:
  - 0.4213434820047359
  - 0.12788457990368443
  yaw_deg: 11.59387124490263
  pictogram:
    task: place
    size: 0.04204288287461226
    facing_deg: 151.3180821508202
    height: null
    tilt_deg: 12.790205019220302
