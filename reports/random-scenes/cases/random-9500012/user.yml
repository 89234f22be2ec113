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
      - 105
      - 63
      - 181
      accent:
      - 50
      - 112
      - 202
      text: null
      seed: 18374470379319827010
  repeat:
  - 3.2241529096801766
  - 4.657109758426922
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 141
      - 163
      - 66
      accent:
      - 207
      - 23
      - 123
      text: null
      seed: 8075240542337216235
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 184
      - 195
      - 75
      accent:
      - 27
      - 74
      - 99
      text: null
      seed: 6434830518434794571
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
  ambient: 0.5208815718381584
  diffuse: 0.48997014291094315
  direction:
  - 0.09266536393363756
  - -0.1626530419506491
  - -1.0
  gain: 1.306915020152211
objects:
- id: o0
  type: hairbrush
  at:
  - 0.38454203032904843
  - 0.378535508071656
  yaw_deg: 21.96317452405578
  pictogram:
    task: scratch
    size: 0.05290451151623246
    facing_deg: 198.4817850616032
    height: null
    tilt_deg: 11.962707350627472
- id: o1
  type: bottle-water
  at:
  - 0.7794343011143133
  - -0.25614464465922204
  yaw_deg: 15.98697318595795
  pictogram:
    task: place
    size: 0.0684555905438423
    facing_deg: 169.71580212692248
    height: null
    tilt_deg: 10.266849435689714
- id: o2
  type: mug-blue
  at:
  - 0.8066292441789495
  - 0.13200296949711357
  yaw_deg: 6.510455698080463
  pictogram:
    task: pick
    size: 0.05489466144965237
    facing_deg: 146.96996709393838
    height: null
    tilt_deg: 10.356564844842712
