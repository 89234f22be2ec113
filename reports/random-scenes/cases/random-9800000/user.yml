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
      - 69
      - 130
      - 233
      accent:
      - 87
      - 47
      - 153
      text: null
      seed: 8290165300458654610
  repeat:
  - 6.442776000642825
  - 9.306232000928526
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 72
      - 154
      - 207
      accent:
      - 95
      - 43
      - 208
      text: null
      seed: 13123661648750938633
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 231
      - 173
      - 36
      accent:
      - 152
      - 72
      - 174
      text: null
      seed: 5439858871258053135
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5788146571393988
  diffuse: 0.3737250567428055
  direction:
  - -0.7524288140349893
  - 0.08447650788641536
  - -1.0
  gain: 0.687151378369177
objects:
- id: o0
  type: spoon
  at:
  - 0.8636989308017194
  - 0.28856260465224315
  yaw_deg: 0.12283839080736669
  pictogram:
    task: place
    size: 0.05915730098366473
    facing_deg: 162.70951758660829
    height: null
    tilt_deg: 15.931203910675968
- id: o1
  type: fork
  at:
  - 0.7900916939712793
  - 0.06793841792659787
  yaw_deg: -8.646889976768314
  pictogram:
    task: place
    size: 0.04667502959695157
    facing_deg: 156.90992435354025
    height: null
    tilt_deg: 0.7108857382966605
- id: o2
  type: book
  at:
  - 0.36197467260659333
  - -0.1789944649644483
  yaw_deg: 16.312531316513358
  pictogram: null
- id: o3
  type: cup-red
  at:
  - 0.6041340428850176
  - -0.12974294144796225
  yaw_deg: 25.615709988583177
  pictogram:
    task: drink
    size: 0.05040398886207367
    facing_deg: 185.59924681785617
    height: null
    tilt_deg: 14.4348729012924
