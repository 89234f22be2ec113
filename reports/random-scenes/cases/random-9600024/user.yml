table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: checks
      base:
      - 126
      - 67
      - 32
      accent:
      - 79
      - 208
      - 133
      text: null
      seed: 615810706107034274
  repeat:
  - 7.654406396071424
  - 11.05636479432539
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: opencv:messi5.jpg
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: checks
      base:
      - 136
      - 189
      - 74
      accent:
      - 203
      - 69
      - 126
      text: null
      seed: 1642014939873045864
  floor_repeat:
  - 40.0
  - 40.0
  posters:
  - texture:
      photo:
        file: opencv:messi5.jpg
        crop: null
    centre:
    - -0.2
    - 0.4
    size:
    - 0.4
    - 0.4
lighting:
  ambient: 0.39696677691220267
  diffuse: 0.7957050580541193
  direction:
  - 0.5548332231135171
  - -0.1296562457836391
  - -1.0
  gain: 0.8208572374698138
objects:
- id: o0
  type: fork
  at:
  - 0.7655355831024944
  - 0.1870061955157395
  yaw_deg: 16.452120922405726
  pictogram:
    task: pick
    size: 0.05142129269599369
    facing_deg: 161.79643831432762
    height: null
    tilt_deg: 6.744669082577266
- id: o1
  type: tea-box
  at:
  - 0.34677547055692715
  - 0.2523136027499428
  yaw_deg: 1.388105364441472
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.8533873158443143
  - -0.3556926603614172
  yaw_deg: 13.400176665342315
  pictogram: null
- id: o3
  type: bottle-juice
  at:
  - 0.4462483719221123
  - -0.05824180384136546
  yaw_deg: 20.75728243208725
  pictogram:
    task: pick
    size: 0.05054506837014304
    facing_deg: 164.42422337545506
    height: null
    tilt_deg: 0.8159212589461085
- id: o4
  type: bottle-juice
  at:
  - 0.5480422945161312
  - -0.2190626028190893
  yaw_deg: 9.264712513870286
  pictogram: null
- id: o5
  type: book
  at:
  - 0.7220763601287014
  - -0.1557789863239774
  yaw_deg: -3.0455648455964734
  pictogram:
    task: place
    size: 0.05795867399586936
    facing_deg: 211.2040885147432
    height: null
    tilt_deg: 14.674804504801893
- id: o6
  type: plate
  at:
  - 0.38330922346222474
  - -0.4227489231323774
  yaw_deg: -25.528582251544552
  pictogram:
    task: place
    size: 0.040384356826638546
    facing_deg: 147.31870156552677
    height: null
    tilt_deg: 13.410304810420662
