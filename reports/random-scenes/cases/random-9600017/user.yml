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
  - 6.555253692728968
  - 9.468699778386288
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:butterfly.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: wood
      base:
      - 33
      - 117
      - 153
      accent:
      - 23
      - 81
      - 133
      text: null
      seed: 3857025813187901294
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
  ambient: 0.5536241845630823
  diffuse: 0.8191492023059067
  direction:
  - -0.6043753768513928
  - -0.7552036238530463
  - -1.0
  gain: 0.8042039140327828
objects:
- id: o0
  type: tea-box
  at:
  - 0.3277627867021749
  - -0.25186924900477087
  yaw_deg: -12.999306981898808
  pictogram:
    task: place
    size: 0.05345927639005782
    facing_deg: 173.35362474319373
    height: null
    tilt_deg: 19.26543809054882
- id: o1
  type: fork
  at:
  - 0.5472116890925384
  - -0.3571252669699658
  yaw_deg: -2.9178485629845525
  pictogram:
    task: eat
    size: 0.04003439314690496
    facing_deg: 147.8854202158083
    height: null
    tilt_deg: 18.309213695923077
- id: o2
  type: lamp
  at:
  - 0.7130608218952847
  - -0.34901150149300086
  yaw_deg: 15.370650573441118
  pictogram: null
