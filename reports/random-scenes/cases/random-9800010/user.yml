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
  - 5.984767089778863
  - 8.644663574125024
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
      kind: stripes
      base:
      - 158
      - 131
      - 124
      accent:
      - 186
      - 119
      - 197
      text: null
      seed: 16851419239682950194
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
  ambient: 0.4279014127046921
  diffuse: 0.614678246086764
  direction:
  - -0.0028501571894608
  - -0.243750610038164
  - -1.0
  gain: 0.7796958540480976
objects:
- id: o0
  type: apple
  at:
  - 0.7958865861153175
  - 0.023457395157443897
  yaw_deg: 13.423118654925958
  pictogram: null
- id: o1
  type: apple
  at:
  - 0.3966071712649138
  - -0.3100273586239719
  yaw_deg: -18.469940768496862
  pictogram: null
- id: o2
  type: fork
  at:
  - 0.4750792211775592
  - 0.044970139605931526
  yaw_deg: 18.755689570862295
  pictogram:
    task: pick
    size: 0.052135990138997806
    facing_deg: 158.29601021534927
    height: null
    tilt_deg: 15.721698985413152
- id: o3
  type: spoon
  at:
  - 0.7070690638999338
  - -0.38388216781392803
  yaw_deg: 5.131355315102184
  pictogram:
    task: pick
    size: 0.06831917703126261
    facing_deg: 166.66368267993653
    height: null
    tilt_deg: 11.444408685338821
- id: o4
  type: lamp
  at:
  - 0.889371795488734
  - 0.4224211357873886
  yaw_deg: 3.705034520195767
  pictogram:
    task: switch-light
    size: 0.04766538114374154
    facing_deg: 153.42491126703274
    height: null
    tilt_deg: 0.08723708304965161
- id: o5
  type: lamp
  at:
  - 0.8755073269369442
  - -0.26724720494902376
  yaw_deg: 24.783234287458562
  pictogram:
    task: switch-light
    size: 0.053110454428690924
    facing_deg: 214.4020080356139
    height: null
    tilt_deg: 8.599042317815574
