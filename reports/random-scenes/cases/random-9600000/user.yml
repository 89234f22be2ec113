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
      - 101
      - 39
      - 50
      accent:
      - 138
      - 48
      - 102
      text: null
      seed: 8342900799006904926
  repeat:
  - 6.918237810478134
  - 9.993010170690638
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: speckle
      base:
      - 146
      - 232
      - 57
      accent:
      - 203
      - 144
      - 187
      text: null
      seed: 6705340558711979391
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6291424812654203
  diffuse: 0.49418816732557913
  direction:
  - -0.18083708798189024
  - 0.46567185292099755
  - -1.0
  gain: 1.059315065370893
objects:
- id: o0
  type: mug-white
  at:
  - 0.5514955240662496
  - -0.21890102350866114
  yaw_deg: 5.248214050642794
  pictogram:
    task: place
    size: 0.04045504297740681
    facing_deg: 170.94822834707048
    height: null
    tilt_deg: 12.99115477802351
- id: o1
  type: plate
  at:
  - 0.4770169224285436
  - 0.3165612464664571
  yaw_deg: 12.347021477126972
  pictogram:
    task: eat
    size: 0.06710945958801637
    facing_deg: 184.85511875767725
    height: null
    tilt_deg: 3.2003989269329347
- id: o2
  type: book
  at:
  - 0.7217465563938152
  - 0.26293266550481403
  yaw_deg: -1.2895643998782305
  pictogram: null
- id: o3
  type: bottle-water
  at:
  - 0.9072984176715577
  - -0.26134831860539975
  yaw_deg: -13.941306059185997
  pictogram:
    task: hand-over
    size: 0.06652139056649148
    facing_deg: 173.18345657409267
    height: null
    tilt_deg: 10.338763766874912
