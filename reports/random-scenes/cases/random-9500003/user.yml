table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 5.730336705704232
  - 8.277153019350557
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 112
      - 222
      - 241
      accent:
      - 35
      - 230
      - 63
      text: null
      seed: 5616944155299460682
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 57
      - 82
      - 62
      accent:
      - 203
      - 83
      - 95
      text: null
      seed: 16561159263495381845
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5658334045002958
  diffuse: 0.3160712215807336
  direction:
  - 0.35600215409322766
  - -0.4686262323389258
  - -1.0
  gain: 0.6353264650215014
objects:
- id: o0
  type: lamp
  at:
  - 0.7806717523898237
  - -0.24458757283708354
  yaw_deg: -16.219244943607936
  pictogram: null
- id: o1
  type: tea-box
  at:
  - 0.6369134508779207
  - 0.3463768939346821
  yaw_deg: 28.72575804548233
  pictogram: null
- id: o2
  type: hairbrush
  at:
  - 0.3649793247394905
  - 0.029144143463360007
  yaw_deg: -26.87402808297048
  pictogram:
    task: pick
    size: 0.04805367642898979
    facing_deg: 181.30833614158257
    height: null
    tilt_deg: 10.241221268037313
