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
      - 129
      - 161
      - 243
      accent:
      - 189
      - 80
      - 182
      text: null
      seed: 11506021795795548487
  repeat:
  - 9.987624111845557
  - 14.426568161554695
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 100
      - 181
      - 207
      accent:
      - 41
      - 192
      - 69
      text: null
      seed: 11852310552454704465
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 62
      - 183
      - 35
      accent:
      - 28
      - 195
      - 82
      text: null
      seed: 9121144986528469542
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:chelsea.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.4675804959216424
  diffuse: 0.3895202027929685
  direction:
  - -0.59581695703289
  - 0.01401401171801564
  - -1.0
  gain: 0.9409993001784698
objects:
- id: o0
  type: mug-white
  at:
  - 0.47524031933967426
  - 0.4472145626911228
  yaw_deg: 1.335155599552941
  pictogram:
    task: place
    size: 0.04763743251177916
    facing_deg: 149.52225890248388
    height: null
    tilt_deg: 2.8322692605569255
- id: o1
  type: spoon
  at:
  - 0.5107333246943153
  - -0.08316657635481542
  yaw_deg: -28.0409097127391
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.8841529183242572
  - 0.10436449922333102
  yaw_deg: 1.455875283938294
  pictogram:
    task: pick
    size: 0.04774480948557675
    facing_deg: 164.65766775976837
    height: null
    tilt_deg: 8.022770713991441
- id: o3
  type: plate
  at:
  - 0.6700338587974458
  - 0.10292290752324806
  yaw_deg: 4.800519734263965
  pictogram:
    task: eat
    size: 0.043445534388957194
    facing_deg: 169.79984751238175
    height: null
    tilt_deg: 6.061073283959644
