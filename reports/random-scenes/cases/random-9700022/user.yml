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
      - 112
      - 26
      - 129
      accent:
      - 96
      - 95
      - 184
      text: null
      seed: 3100804194697371087
  repeat:
  - 4.474372971068217
  - 6.462983180431868
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 214
      - 50
      - 27
      accent:
      - 227
      - 186
      - 198
      text: null
      seed: 13074489978191241959
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 40
      - 82
      - 94
      accent:
      - 220
      - 114
      - 182
      text: null
      seed: 12409647108948103269
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3536190550247021
  diffuse: 0.4250595485055024
  direction:
  - -0.5510070806019094
  - -0.13498376119769306
  - -1.0
  gain: 1.070704976227413
objects:
- id: o0
  type: mug-blue
  at:
  - 0.7561512390063545
  - -0.4452066931413599
  yaw_deg: -20.697846174958215
  pictogram:
    task: pick
    size: 0.058648393202898066
    facing_deg: 145.9001727379046
    height: null
    tilt_deg: 0.4386094556997078
- id: o1
  type: lamp
  at:
  - 0.578016618694946
  - -0.1587121907302371
  yaw_deg: -3.4066226925654277
  pictogram:
    task: switch-light
    size: 0.06724359550435069
    facing_deg: 149.85970475665
    height: null
    tilt_deg: 14.721164185219177
- id: o2
  type: plate
  at:
  - 0.7233685243275771
  - 0.14544739415741983
  yaw_deg: 7.092476241327418
  pictogram:
    task: pick
    size: 0.059533475045352155
    facing_deg: 204.36305483424468
    height: null
    tilt_deg: 10.071564890700078
