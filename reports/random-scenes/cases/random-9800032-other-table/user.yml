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
      - 158
      - 66
      - 160
      accent:
      - 230
      - 176
      - 204
      text: null
      seed: 16831042511211874264
  repeat:
  - 8.479328803241591
  - 12.247919382460076
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 86
      - 89
      - 84
      accent:
      - 99
      - 242
      - 34
      text: null
      seed: 2894511872071301926
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 203
      - 127
      - 77
      accent:
      - 128
      - 35
      - 232
      text: null
      seed: 11730847777420017396
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.35826123647678126
  diffuse: 0.8430955728865978
  direction:
  - -0.02820031486973984
  - -0.1331866152702993
  - -1.0
  gain: 0.8989138309249981
objects:
- id: o0
  type: cup-red
  at:
  - 0.5899693186611276
  - 0.1827776447841238
  yaw_deg: 22.370910176223845
  pictogram:
    task: drink
    size: 0.0679205221585373
    facing_deg: 147.32597498514318
    height: null
    tilt_deg: 15.957918106641905
- id: o1
  type: plate
  at:
  - 0.5699785419336632
  - -0.33246588502585805
  yaw_deg: -6.8170053934155845
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.7958280770341681
  - -0.24495844547279166
  yaw_deg: -25.390527560628506
  pictogram: null
