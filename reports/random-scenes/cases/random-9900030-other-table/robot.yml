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
      - 127
      - 93
      - 240
      accent:
      - 202
      - 29
      - 159
      text: null
      seed: 16835835016071885138
  repeat:
  - 8.532341165480757
  - 12.324492794583316
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 60
      - 55
      - 68
      accent:
      - 31
      - 74
      - 152
      text: null
      seed: 4800726790368521725
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3645363605500905
  diffuse: 0.6159230640671762
  direction:
  - 0.07363234214305514
  - 0.1277508285312372
  - -1.0
  gain: 1.1259459931695335
objects:
- id: o0
  type: cup-red
  at:
  - 0.6511834660508277
  - -0.3959831779453424
  yaw_deg: -25.693707202810316
  pictogram: null
- id: o1
  type: bottle-water
  at:
  - 0.3943019617501281
  - 0.17817158920156323
  yaw_deg: 7.50274065020254
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.598142045387974
  - -0.17308802862574116
  yaw_deg: 18.880864808837956
  pictogram:
    task: eat
    size: 0.05452083626546186
    facing_deg: 169.75432285464072
    height: null
    tilt_deg: 6.643944066052057
- id: o3
  type: plate
  at:
  - 0.9127647033297475
  - 0.02959341348288378
  yaw_deg: 5.171508969615516
  pictogram:
    task: fill-cup
    size: 0.06724230272310106
    facing_deg: 205.57588413341864
    height: null
    tilt_deg: 7.672604946948174
