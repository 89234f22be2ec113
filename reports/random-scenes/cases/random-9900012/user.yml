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
  - 7.4525280268004845
  - 10.764762705378478
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 113
      - 27
      - 73
      accent:
      - 34
      - 136
      - 163
      text: null
      seed: 4293674745226156764
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 137
      - 184
      - 130
      accent:
      - 24
      - 240
      - 104
      text: null
      seed: 16238071589450152850
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:butterfly.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6727922703243214
  diffuse: 0.39904140008226113
  direction:
  - -0.7252596976522683
  - 0.4753094157559019
  - -1.0
  gain: 0.840908532658424
objects:
- id: o0
  type: book
  at:
  - 0.4663815604245669
  - 0.08195263480280764
  yaw_deg: -8.175933707082343
  pictogram:
    task: place
    size: 0.05146637330021125
    facing_deg: 148.71276906029505
    height: null
    tilt_deg: 6.496859101702999
- id: o1
  type: fork
  at:
  - 0.7013451298544033
  - -0.3425046162963209
  yaw_deg: -12.100087214734792
  pictogram:
    task: place
    size: 0.04072360372308887
    facing_deg: 169.5047702669314
    height: null
    tilt_deg: 18.720198826690467
- id: o2
  type: book
  at:
  - 0.741279290415066
  - 0.4336741106475005
  yaw_deg: -16.06354403343619
  pictogram: null
- id: o3
  type: mug-white
  at:
  - 0.36792676811911823
  - 0.23404183270419043
  yaw_deg: -23.29447495966335
  pictogram:
    task: place
    size: 0.060002329538286325
    facing_deg: 170.5026315768973
    height: null
    tilt_deg: 10.041201675640083
