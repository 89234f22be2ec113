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
      - 70
      - 40
      - 98
      accent:
      - 101
      - 161
      - 52
      text: null
      seed: 5414071380367561414
  repeat:
  - 5.310795046055587
  - 7.671148399858069
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 99
      - 226
      - 151
      accent:
      - 180
      - 226
      - 173
      text: null
      seed: 14117163464029482842
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 186
      - 188
      - 184
      accent:
      - 132
      - 120
      - 68
      text: null
      seed: 409905114887511731
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:starry_night.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.635343514585771
  diffuse: 0.6095388941378332
  direction:
  - 0.36281858823120805
  - 0.5909976274570117
  - -1.0
  gain: 1.02148478649673
objects:
- id: o0
  type: plate
  at:
  - 0.33774859731075524
  - 0.2428863524550848
  yaw_deg: 15.917401537128384
  pictogram:
    task: eat
    size: 0.05215937119472012
    facing_deg: 165.1062898120718
    height: null
    tilt_deg: 6.51556456275987
- id: o1
  type: plate
  at:
  - 0.8692628246278005
  - -0.028766956038924985
  yaw_deg: 21.41015706497845
  pictogram: null
- id: o2
  type: cup-red
  at:
  - 0.5353981039043297
  - 0.07725260182034087
  yaw_deg: -9.96644017454722
  pictogram:
    task: place
    size: 0.06844391189375419
    facing_deg: 158.50640590491298
    height: null
    tilt_deg: 15.541046984476608
- id: o3
  type: bottle-juice
  at:
  - 0.701715521785865
  - 0.3833838357247563
  yaw_deg: -12.603082675314774
  pictogram: null
- id: o4
  type: tea-box
  at:
  - 0.7917403075527036
  - -0.40921313473810694
  yaw_deg: 19.125849730878464
  pictogram:
    task: hand-over
    size: 0.06433801139431351
    facing_deg: 188.55119565720474
    height: null
    tilt_deg: 11.060041735064377
- id: o5
  type: bottle-water
  at:
  - 0.6779950508667523
  - -0.1399352741166707
  yaw_deg: 2.511270611537377
  pictogram:
    task: pick
    size: 0.06663391062287455
    facing_deg: 149.76329940730426
    height: null
    tilt_deg: 13.852274645183442
