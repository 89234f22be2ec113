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
  - 9.805602957660994
  - 14.163648716621436
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: wood
      base:
      - 83
      - 149
      - 22
      accent:
      - 222
      - 33
      - 145
      text: null
      seed: 1135318583635260983
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:HappyFish.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.6774303119802031
  diffuse: 0.5473511425394982
  direction:
  - -0.6875511439092016
  - 0.3400477987923174
  - -1.0
  gain: 1.3854801630355111
objects:
- id: o0
  type: book
  at:
  - 0.7774791338769842
  - -0.4409703084648351
  yaw_deg: 28.426303175187385
  pictogram:
    task: pick
    size: 0.042667432136451924
    facing_deg: 188.07178296594458
    height: null
    tilt_deg: 13.180722779870319
- id: o1
  type: book
  at:
  - 0.5121282375367187
  - -0.2996808988194798
  yaw_deg: 15.714017354385646
  pictogram:
    task: hand-over
    size: 0.06619300684200612
    facing_deg: 176.6690960995079
    height: null
    tilt_deg: 18.65207412376843
- id: o2
  type: lamp
  at:
  - 0.6068965428782375
  - 0.15544390902638228
  yaw_deg: -28.669480159423827
  pictogram:
    task: switch-light
    size: 0.06365214680280322
    facing_deg: 180.28346728049826
    height: null
    tilt_deg: 1.522907037029686
- id: o3
  type: hairbrush
  at:
  - 0.3513294224000871
  - 0.41661881790605604
  yaw_deg: -4.7332437197128705
  pictogram:
    task: pick
    size: 0.06259252155031411
    facing_deg: 182.33792466202598
    height: null
    tilt_deg: 13.208782151503403
- id: o4
  type: book
  at:
  - 0.6800676384502587
  - 0.4384297937712816
  yaw_deg: 25.39976699525686
  pictogram:
    task: place
    size: 0.06180098740529774
    facing_deg: 206.94556596576518
    height: null
    tilt_deg: 9.77850777192414
