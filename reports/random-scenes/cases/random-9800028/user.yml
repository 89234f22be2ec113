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
      - 59
      - 248
      - 133
      accent:
      - 165
      - 154
      - 55
      text: null
      seed: 4826462852480371421
  repeat:
  - 8.123473120643757
  - 11.733905618707649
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
      kind: wood
      base:
      - 217
      - 62
      - 160
      accent:
      - 181
      - 157
      - 229
      text: null
      seed: 3051543147440140585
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
  ambient: 0.38547932588192624
  diffuse: 0.45140366854060326
  direction:
  - 0.5404805464902538
  - 0.7363511933301048
  - -1.0
  gain: 0.6137300909918978
objects:
- id: o0
  type: book
  at:
  - 0.8756332800778615
  - 0.4295499863851211
  yaw_deg: -2.765485716442914
  pictogram:
    task: place
    size: 0.06589238971110689
    facing_deg: 146.83244005474103
    height: null
    tilt_deg: 10.00238743687197
- id: o1
  type: spoon
  at:
  - 0.4886422410891875
  - 0.34258079727024066
  yaw_deg: -20.279147216623997
  pictogram:
    task: place
    size: 0.048498470778603926
    facing_deg: 198.10087420529297
    height: null
    tilt_deg: 0.5851913831316757
- id: o2
  type: mug-blue
  at:
  - 0.41648110026331875
  - -0.23878652473783157
  yaw_deg: 23.745756809351988
  pictogram: null
- id: o3
  type: bottle-juice
  at:
  - 0.3942934492016615
  - -0.06608380403137626
  yaw_deg: 11.811289114697104
  pictogram: null
