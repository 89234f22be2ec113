table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:chelsea.png
      crop: null
  repeat:
  - 5.036953531637101
  - 7.275599545698035
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:grass.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 49
      - 31
      - 33
      accent:
      - 108
      - 116
      - 29
      text: null
      seed: 10645710847857355852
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
  ambient: 0.3917859720329557
  diffuse: 0.4152755528166424
  direction:
  - -0.025138198918354226
  - 0.007914263424086743
  - -1.0
  gain: 0.8930322743862033
objects:
- id: o0
  type: lamp
  at:
  - 0.6019799908094375
  - -0.06111918277070405
  yaw_deg: 0.47318878074592163
  pictogram:
    task: hand-over
    size: 0.048006638107231665
    facing_deg: 184.44284924979075
    height: null
    tilt_deg: 4.9982754627533765
- id: o1
  type: apple
  at:
  - 0.8606247369365352
  - 0.1442136476248078
  yaw_deg: -20.327533796591986
  pictogram: null
- id: o2
  type: lamp
  at:
  - 0.7083284749242721
  - -0.1815649304496284
  yaw_deg: -15.789102472492718
  pictogram:
    task: switch-light
    size: 0.04894379792022434
    facing_deg: 151.4006629362965
    height: null
    tilt_deg: 10.71971409968581
- id: o3
  type: lamp
  at:
  - 0.5844113776677935
  - 0.2905743521911613
  yaw_deg: -17.426644169640667
  pictogram:
    task: switch-light
    size: 0.0688312546329638
    facing_deg: 146.65767271743294
    height: null
    tilt_deg: 15.999436313243077
- id: o4
  type: mug-blue
  at:
  - 0.6576015900548803
  - 0.1088009511670995
  yaw_deg: -23.388164147684016
  pictogram:
    task: fill-cup
    size: 0.0405809384063823
    facing_deg: 162.6221121172399
    height: null
    tilt_deg: 13.300562126285534
- id: o5
  type: plate
  at:
  - 0.36499353215798336
  - 0.41782890764661185
  yaw_deg: 29.08975251852909
  pictogram: null
- id: o6
  type: bottle-water
  at:
  - 0.42120710008885315
  - 0.15967856257444746
  yaw_deg: -17.52249455224428
  pictogram:
    task: drink
    size: 0.060509017755283626
    facing_deg: 210.40885499867295
    height: null
    tilt_deg: 16.430286508193838
