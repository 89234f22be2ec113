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
  - 5.551399374654469
  - 8.018687985612011
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    pattern:
      kind: speckle
      base:
      - 42
      - 106
      - 136
      accent:
      - 219
      - 248
      - 121
      text: null
      seed: 5273042892800501202
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 126
      - 153
      - 103
      accent:
      - 238
      - 237
      - 222
      text: null
      seed: 9545824247287567215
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
  ambient: 0.28433956889553036
  diffuse: 0.42001829351456044
  direction:
  - 0.42317484317348075
  - -0.5682764907042923
  - -1.0
  gain: 0.9323139325808166
objects:
- id: o0
  type: hairbrush
  at:
  - 0.47952162607913645
  - 0.08450936462501871
  yaw_deg: -23.949874296620454
  pictogram:
    task: brush
    size: 0.05961063091796549
    facing_deg: 153.04529174271883
    height: null
    tilt_deg: 19.177211846819603
- id: o1
  type: bottle-juice
  at:
  - 0.3996721584946137
  - 0.3215800359298013
  yaw_deg: 7.677187820554032
  pictogram: null
- id: o2
  type: bottle-juice
  at:
  - 0.5681911292250386
  - -0.0684206048904445
  yaw_deg: -8.368810293318639
  pictogram:
    task: place
    size: 0.042401586876239156
    facing_deg: 201.48187933801398
    height: null
    tilt_deg: 13.967344520755347
- id: o3
  type: lamp
  at:
  - 0.6248704966093602
  - 0.32534525428346994
  yaw_deg: 16.2489467057079
  pictogram:
    task: switch-light
    size: 0.04593835196948689
    facing_deg: 175.5878526562626
    height: null
    tilt_deg: 0.12348025819124864
- id: o4
  type: mug-white
  at:
  - 0.8854027347752775
  - -0.4214016511554035
  yaw_deg: 0.2365435930738755
  pictogram:
    task: place
    size: 0.057289735996824416
    facing_deg: 166.29143341783856
    height: null
    tilt_deg: 6.27585783772679
