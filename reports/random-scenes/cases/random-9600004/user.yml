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
  - 4.064789605830169
  - 5.871362763976911
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:blox.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 21
      - 157
      - 64
      accent:
      - 223
      - 175
      - 142
      text: null
      seed: 11132996679513712974
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5338651557313719
  diffuse: 0.5880651881251096
  direction:
  - -0.0016371265772378019
  - -0.08385564817921254
  - -1.0
  gain: 0.6102038478550718
objects:
- id: o0
  type: bottle-water
  at:
  - 0.5599848451669902
  - 0.3883451775654628
  yaw_deg: 14.442383200679146
  pictogram:
    task: pick
    size: 0.05008713368972207
    facing_deg: 169.89700554374008
    height: null
    tilt_deg: 9.981571692896388
- id: o1
  type: plate
  at:
  - 0.732687536354285
  - -0.33092320141063913
  yaw_deg: 24.931297473607202
  pictogram: null
- id: o2
  type: bottle-water
  at:
  - 0.6332838440777012
  - 0.0856876539742185
  yaw_deg: 13.102421366419847
  pictogram:
    task: pick
    size: 0.06314526256339476
    facing_deg: 156.14867064058058
    height: null
    tilt_deg: 9.588375813535244
- id: o3
  type: book
  at:
  - 0.775874452955337
  - -0.0052563400816739055
  yaw_deg: -8.685650168058999
  pictogram:
    task: place
    size: 0.04795176654220656
    facing_deg: 168.3280526145216
    height: null
    tilt_deg: 9.402588880553196
- id: o4
  type: mug-blue
  at:
  - 0.49568438662175385
  - -0.20005398425459067
  yaw_deg: 27.935839892894442
  pictogram:
    task: drink
    size: 0.06851857345769995
    facing_deg: 206.24744956435615
    height: null
    tilt_deg: 1.176799395946384
- id: o5
  type: apple
  at:
  - 0.7508999703696838
  - 0.41491650618585096
  yaw_deg: 4.250063525874197
  pictogram: null
