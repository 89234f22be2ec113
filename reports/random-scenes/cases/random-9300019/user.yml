table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 7.160705800829227
  - 10.343241712308885
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 28
      - 182
      - 193
      accent:
      - 189
      - 36
      - 180
      text: null
      seed: 11661451939595956697
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 215
      - 63
      - 193
      accent:
      - 182
      - 124
      - 78
      text: null
      seed: 16988761577661413836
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
  ambient: 0.4600620157961176
  diffuse: 0.33312170692002185
  direction:
  - -0.5261448743827316
  - 0.24423809126286078
  - -1.0
  gain: 1.3365015476437088
objects:
- id: o0
  type: book
  at:
  - 0.5658649070433892
  - -0.06851086370627693
  yaw_deg: 23.763624495303347
  pictogram:
    task: eat
    size: 0.05743638446779088
    facing_deg: 173.67441747301686
    height: null
    tilt_deg: 1.6050847035067006
- id: o1
  type: lamp
  at:
  - 0.3268181020218313
  - 0.044579206009338894
  yaw_deg: 5.170350917652577
  pictogram:
    task: eat
    size: 0.05488823410744627
    facing_deg: 180.61273769750449
    height: null
    tilt_deg: 1.345165039699463
- id: o2
  type: bottle-water
  at:
  - 0.8108030971787155
  - 0.0763630210572992
  yaw_deg: 5.218105613766781
  pictogram:
    task: pick
    size: 0.06189935454116152
    facing_deg: 193.9271465080905
    height: null
    tilt_deg: 2.2706871369028825
- id: o3
  type: plate
  at:
  - 0.6710972042815565
  - 0.4282231749638397
  yaw_deg: -26.98474321666781
  pictogram: null
- id: o4
  type: mug-blue
  at:
  - 0.5611195298392535
  - 0.15407012023775907
  yaw_deg: 12.495650418414158
  pictogram:
    task: switch-light
    size: 0.04609832045183034
    facing_deg: 188.69577810706065
    height: null
    tilt_deg: 14.579236556793681
- id: o5
  type: apple
  at:
  - 0.850788471072583
  - 0.23355347779751404
  yaw_deg: 15.428350044525907
  pictogram:
    task: switch-light
    size: 0.04171810256794563
    facing_deg: 182.2245997103454
    height: null
    tilt_deg: 15.940263710856115
- id: o6
  type: apple
  at:
  - 0.45782773796936493
  - -0.2786745835058282
  yaw_deg: -22.98826386030712
  pictogram: null
