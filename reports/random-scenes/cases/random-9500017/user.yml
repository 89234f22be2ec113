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
      - 228
      - 37
      - 158
      accent:
      - 132
      - 197
      - 36
      text: null
      seed: 11482953103045977787
  repeat:
  - 9.960598144413218
  - 14.387530653041317
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 205
      - 163
      - 74
      accent:
      - 43
      - 154
      - 221
      text: null
      seed: 6523853052386235998
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 41
      - 106
      - 177
      accent:
      - 131
      - 33
      - 167
      text: null
      seed: 1499523955260475173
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
  ambient: 0.3335817347669964
  diffuse: 0.721196717324001
  direction:
  - 0.3135725316007876
  - -0.7790345076704018
  - -1.0
  gain: 0.8265256893285006
objects:
- id: o0
  type: fork
  at:
  - 0.3832851742652157
  - 0.2713768708573414
  yaw_deg: 27.17721927695571
  pictogram: null
- id: o1
  type: cup-red
  at:
  - 0.5766635578761504
  - -0.14444365799662104
  yaw_deg: -5.838596843657772
  pictogram:
    task: hand-over
    size: 0.06526649476113076
    facing_deg: 165.48753923681704
    height: null
    tilt_deg: 19.266480489680937
- id: o2
  type: book
  at:
  - 0.6222416190014984
  - 0.24830114691537875
  yaw_deg: -1.9745660873791948
  pictogram:
    task: hand-over
    size: 0.04701538127342796
    facing_deg: 146.4163155288696
    height: null
    tilt_deg: 4.611166791219299
- id: o3
  type: fork
  at:
  - 0.7783485114043988
  - -0.27473965372621906
  yaw_deg: -10.94572540718367
  pictogram:
    task: place
    size: 0.05113327899873131
    facing_deg: 210.64424559941966
    height: null
    tilt_deg: 10.173849249762101
- id: o4
  type: tea-box
  at:
  - 0.5577764277515085
  - 0.08098115046171382
  yaw_deg: -0.16881650571795248
  pictogram:
    task: pick
    size: 0.053081210032111824
    facing_deg: 168.3356138622189
    height: null
    tilt_deg: 15.539659482064025
- id: o5
  type: lamp
  at:
  - 0.8214859190639562
  - 0.2921379790534907
  yaw_deg: 21.160178972862653
  pictogram: null
