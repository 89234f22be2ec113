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
  - 6.52489278927373
  - 9.424845140062054
room:
  wall_x: 1.5
  floor_z: -0.74
  wall:
    photo:
      file: skimage:chelsea.png
      crop: null
  wall_repeat:
  - 40.0
  - 20.0
  floor:
    pattern:
      kind: stripes
      base:
      - 118
      - 192
      - 53
      accent:
      - 206
      - 45
      - 108
      text: null
      seed: 10050859946893799882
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
  ambient: 0.45840038611851924
  diffuse: 0.45756990964469896
  direction:
  - -0.624279687007104
  - -0.45287625139092785
  - -1.0
  gain: 0.8240092695637227
objects:
- id: o0
  type: mug-white
  at:
  - 0.6911025072279942
  - 0.14106683712708243
  yaw_deg: -22.745725500534242
  pictogram:
    task: pick
    size: 0.043739423282468264
    facing_deg: 172.604060032032
    height: null
    tilt_deg: 5.710721012322284
- id: o1
  type: cup-red
  at:
  - 0.6204700474162226
  - -0.41159931358239066
  yaw_deg: -16.02369887576819
  pictogram:
    task: pick
    size: 0.06546395286757895
    facing_deg: 181.02585295244984
    height: null
    tilt_deg: 6.266596608015789
- id: o2
  type: fork
  at:
  - 0.5185360744226665
  - 0.4094557234820082
  yaw_deg: 17.024822744526965
  pictogram:
    task: pick
    size: 0.048877146487197556
    facing_deg: 197.14407427031185
    height: null
    tilt_deg: 13.47985830955501
- id: o3
  type: hairbrush
  at:
  - 0.43884840881208603
  - -0.2677280735442203
  yaw_deg: -26.069140226474673
  pictogram: null
