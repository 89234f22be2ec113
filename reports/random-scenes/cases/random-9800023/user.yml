table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:blox.jpg
      crop: null
  repeat:
  - 8.9038717879734
  - 12.8611481381838
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 173
      - 172
      - 115
      accent:
      - 235
      - 223
      - 213
      text: null
      seed: 10816136020721507534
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
  ambient: 0.49113271286012566
  diffuse: 0.3961024140896773
  direction:
  - -0.7656489716563833
  - 0.4592565401344817
  - -1.0
  gain: 0.5770382591206116
objects:
- id: o0
  type: hairbrush
  at:
  - 0.3552122314257281
  - -0.10274598963501327
  yaw_deg: 0.2938767243513709
  pictogram:
    task: scratch
    size: 0.04692057005422721
    facing_deg: 145.474022860335
    height: null
    tilt_deg: 15.987936548584965
- id: o1
  type: tea-box
  at:
  - 0.8294886328635038
  - 0.31682162299842737
  yaw_deg: 10.023210350788972
  pictogram:
    task: pick
    size: 0.044156758749638154
    facing_deg: 150.1105147925647
    height: null
    tilt_deg: 6.999632462949625
- id: o2
  type: mug-blue
  at:
  - 0.468792793190435
  - 0.2983805605571532
  yaw_deg: -0.13114810187452974
  pictogram:
    task: drink
    size: 0.04782641602297348
    facing_deg: 183.3613969825366
    height: null
    tilt_deg: 19.65693489257401
- id: o3
  type: mug-blue
  at:
  - 0.7377972217308282
  - -0.44727563894905886
  yaw_deg: -16.347393218257306
  pictogram:
    task: drink
    size: 0.06738940716748729
    facing_deg: 196.32269905935823
    height: null
    tilt_deg: 16.060155918583284
- id: o4
  type: bottle-juice
  at:
  - 0.6946702865042519
  - -0.15815078374497926
  yaw_deg: -0.8714558631164451
  pictogram:
    task: pick
    size: 0.04312275486622745
    facing_deg: 193.0308622666846
    height: null
    tilt_deg: 17.46411196265639
- id: o5
  type: lamp
  at:
  - 0.6506369717832884
  - 0.1017092746516763
  yaw_deg: -11.378587917552068
  pictogram:
    task: switch-light
    size: 0.05521154729574363
    facing_deg: 201.34427464759546
    height: null
    tilt_deg: 3.9798179462545935
