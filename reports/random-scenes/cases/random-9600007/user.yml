table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:grass.png
      crop: null
  repeat:
  - 3.7264350760830425
  - 5.382628443231061
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 230
      - 112
      - 245
      accent:
      - 76
      - 28
      - 38
      text: null
      seed: 12639148163829785110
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
  ambient: 0.4610104778333733
  diffuse: 0.27557049840459097
  direction:
  - 0.03751099435464378
  - -0.7592275687966759
  - -1.0
  gain: 0.8738947928375352
objects:
- id: o0
  type: fork
  at:
  - 0.6579111172378403
  - 0.2877515465617111
  yaw_deg: -11.48072222696037
  pictogram:
    task: pick
    size: 0.05610805553134778
    facing_deg: 185.3380955444863
    height: null
    tilt_deg: 7.036076648598786
- id: o1
  type: cup-red
  at:
  - 0.5865730832971031
  - -0.42072552209937175
  yaw_deg: 26.510158039405837
  pictogram:
    task: pick
    size: 0.041118695040611476
    facing_deg: 196.12749806204516
    height: null
    tilt_deg: 6.5228744752134515
- id: o2
  type: mug-blue
  at:
  - 0.7535155546815359
  - 0.1422545787745155
  yaw_deg: -25.06240631238388
  pictogram: null
- id: o3
  type: fork
  at:
  - 0.4807361837400771
  - -0.11480332052624093
  yaw_deg: -3.153545990996914
  pictogram: null
- id: o4
  type: plate
  at:
  - 0.8858112071912867
  - 0.44767776056638287
  yaw_deg: -25.845859720439076
  pictogram:
    task: pick
    size: 0.04832942629658236
    facing_deg: 177.5294763661511
    height: null
    tilt_deg: 10.17231361584177
