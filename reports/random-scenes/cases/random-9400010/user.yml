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
  - 8.178602946668473
  - 11.81353758963224
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 173
      - 154
      - 63
      accent:
      - 34
      - 196
      - 134
      text: null
      seed: 2562516192409100546
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: speckle
      base:
      - 243
      - 177
      - 74
      accent:
      - 196
      - 41
      - 91
      text: null
      seed: 7982216786689673197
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
  ambient: 0.2753234523147713
  diffuse: 0.6570611664303494
  direction:
  - -0.17184078864827124
  - 0.5370614121780861
  - -1.0
  gain: 0.9018855064419056
objects:
- id: o0
  type: fork
  at:
  - 0.8841450039164798
  - -0.1323625483331591
  yaw_deg: -0.9928450640009991
  pictogram:
    task: eat
    size: 0.06410266131589759
    facing_deg: 179.27175808395805
    height: null
    tilt_deg: 15.314503371324575
- id: o1
  type: fork
  at:
  - 0.6182914110274175
  - 0.30182856435088096
  yaw_deg: 8.649615313627251
  pictogram:
    task: eat
    size: 0.050934509630364375
    facing_deg: 213.71441796720637
    height: null
    tilt_deg: 15.664974427291295
- id: o2
  type: plate
  at:
  - 0.6374501707715646
  - 0.10738640486564979
  yaw_deg: 20.517576639464792
  pictogram: null
- id: o3
  type: book
  at:
  - 0.5637778940794271
  - -0.3957895451818968
  yaw_deg: 4.459824418700769
  pictogram:
    task: place
    size: 0.06019090779293125
    facing_deg: 149.73769522915404
    height: null
    tilt_deg: 9.5549179504179
- id: o4
  type: plate
  at:
  - 0.4150110574998287
  - 0.2543013809273603
  yaw_deg: 13.128211621277735
  pictogram:
    task: eat
    size: 0.06267079204397007
    facing_deg: 203.81967819752765
    height: null
    tilt_deg: 8.617817467612984
- id: o5
  type: book
  at:
  - 0.4698766949145281
  - -0.07412377229712122
  yaw_deg: 16.688552371709626
  pictogram:
    task: pick
    size: 0.06984980569015758
    facing_deg: 150.819048154966
    height: null
    tilt_deg: 13.528645566326368
