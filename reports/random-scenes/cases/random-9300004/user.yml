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
      - 40
      - 22
      - 183
      accent:
      - 118
      - 156
      - 127
      text: null
      seed: 3055280706030457293
  repeat:
  - 3.2113776757710415
  - 4.6386566427803935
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
      - 59
      - 205
      - 196
      accent:
      - 188
      - 94
      - 192
      text: null
      seed: 17183685082014041715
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
  ambient: 0.5651620029047421
  diffuse: 0.6553722443525413
  direction:
  - -0.5887209855118493
  - 0.08305173071368155
  - -1.0
  gain: 1.0166714293730144
objects:
- id: o0
  type: cup-red
  at:
  - 0.6140194516582601
  - 0.4215215987814913
  yaw_deg: -29.660536896143633
  pictogram:
    task: switch-light
    size: 0.05470860189069694
    facing_deg: 175.4598837310043
    height: null
    tilt_deg: 16.020207827953016
- id: o1
  type: plate
  at:
  - 0.4605067470486076
  - -0.25492118759178817
  yaw_deg: 25.963848544469847
  pictogram: null
- id: o2
  type: tea-box
  at:
  - 0.8557929034774394
  - -0.1351010805448469
  yaw_deg: -0.8457094283528974
  pictogram: null
- id: o3
  type: plate
  at:
  - 0.6629731037895641
  - -0.19540659005439256
  yaw_deg: 9.857431436870776
  pictogram:
    task: switch-light
    size: 0.04052402269540949
    facing_deg: 145.78834092477788
    height: null
    tilt_deg: 0.5954113259170901
