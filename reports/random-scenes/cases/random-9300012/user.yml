table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:HappyFish.jpg
      crop: null
  repeat:
  - 4.7831916587884304
  - 6.909054618249955
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: wood
      base:
      - 91
      - 49
      - 106
      accent:
      - 83
      - 106
      - 23
      text: null
      seed: 17310446950013012191
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: checks
      base:
      - 200
      - 184
      - 55
      accent:
      - 227
      - 91
      - 224
      text: null
      seed: 8666405012457533701
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.5831221200627987
  diffuse: 0.6998400341876079
  direction:
  - -0.2082197705960439
  - -0.18885073472834857
  - -1.0
  gain: 1.0481987778429167
objects:
- id: o0
  type: mug-white
  at:
  - 0.7741851876489894
  - -0.20845823210580244
  yaw_deg: 19.58746555210338
  pictogram:
    task: drink
    size: 0.04293127632073623
    facing_deg: 149.47867088904758
    height: null
    tilt_deg: 6.394511469140811
- id: o1
  type: mug-white
  at:
  - 0.85217135401708
  - 0.4312379593326856
  yaw_deg: 14.52028722530487
  pictogram:
    task: switch-light
    size: 0.04330150310968968
    facing_deg: 181.35343579734763
    height: null
    tilt_deg: 14.994071834862401
- id: o2
  type: mug-blue
  at:
  - 0.5335696089942115
  - -0.11957371495440246
  yaw_deg: -4.624313396694912
  pictogram:
    task: place
    size: 0.04940831972103076
    facing_deg: 159.5203228263029
    height: null
    tilt_deg: 6.402358934797929
- id: o3
  type: cup-red
  at:
  - 0.33383779536810176
  - 0.26252137075752585
  yaw_deg: -7.89838536256287
  pictogram: null
- id: o4
  type: bottle-juice
  at:
  - 0.9087890912198402
  - 0.1824757430046544
  yaw_deg: -14.531324345547304
  pictogram: null
- id: o5
  type: cup-red
  at:
  - 0.429267779409763
  - 0.08234481152154292
  yaw_deg: -6.7060690635881635
  pictogram:
    task: drink
    size: 0.04250481944216557
    facing_deg: 206.85342135675174
    height: null
    tilt_deg: 6.385117296319516
- id: o6
  type: book
  at:
  - 0.7656347237023604
  - -0.4335229921493463
  yaw_deg: -10.172399631546867
  pictogram:
    task: hand-over
    size: 0.04197666080692935
    facing_deg: 180.2030914821965
    height: null
    tilt_deg: 5.091262825492269
- id: o7
  type: cup-red
  at:
  - 0.6638254142919632
  - 0.43392825324140993
  yaw_deg: -17.01777026900398
  pictogram:
    task: place
    size: 0.04236750074105697
    facing_deg: 195.30784808030242
    height: null
    tilt_deg: 2.3175065895851743
