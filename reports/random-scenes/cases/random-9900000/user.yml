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
      - 150
      - 81
      - 49
      accent:
      - 156
      - 47
      - 96
      text: null
      seed: 6664286653856226670
  repeat:
  - 8.627796225193663
  - 12.462372325279734
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 172
      - 73
      - 90
      accent:
      - 106
      - 53
      - 199
      text: null
      seed: 7720414130981250041
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: skimage:gravel.png
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.3444147788108673
  diffuse: 0.4325201784072702
  direction:
  - 0.48302319084706524
  - 0.07824758792096698
  - -1.0
  gain: 1.533994239178979
objects:
- id: o0
  type: plate
  at:
  - 0.5623168913930356
  - 0.26224368560432343
  yaw_deg: 11.821096584100793
  pictogram:
    task: pick
    size: 0.04500646778376162
    facing_deg: 151.87038305314124
    height: null
    tilt_deg: 6.481166161406433
- id: o1
  type: mug-blue
  at:
  - 0.7263638458487771
  - 0.3886056373627314
  yaw_deg: -2.6153380085157494
  pictogram:
    task: drink
    size: 0.046786908006728696
    facing_deg: 213.9383211913954
    height: null
    tilt_deg: 11.880880025706372
- id: o2
  type: spoon
  at:
  - 0.8648990760219993
  - 0.11282152267500348
  yaw_deg: 0.22935551500040674
  pictogram:
    task: place
    size: 0.06942766174914927
    facing_deg: 151.94080286098608
    height: null
    tilt_deg: 6.752194349555931
- id: o3
  type: mug-white
  at:
  - 0.36214464870985585
  - -0.3761047977509406
  yaw_deg: 16.150272381827037
  pictogram:
    task: pick
    size: 0.052039006719223915
    facing_deg: 174.9525534302634
    height: null
    tilt_deg: 6.465216727570202
- id: o4
  type: cup-red
  at:
  - 0.6463472313543491
  - 0.08579827129326408
  yaw_deg: 22.50439955793884
  pictogram:
    task: place
    size: 0.043957241855328275
    facing_deg: 156.1373884561153
    height: null
    tilt_deg: 3.087612289792143
