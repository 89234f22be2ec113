table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: skimage:gravel.png
      crop: null
  repeat:
  - 8.240960824135808
  - 11.903610079307278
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
      - 223
      - 206
      - 239
      accent:
      - 228
      - 118
      - 166
      text: null
      seed: 8178683325582545841
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: opencv:blox.jpg
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.44703002915105694
  diffuse: 0.3210305180137781
  direction:
  - 0.07403138377595941
  - -0.26219686486653015
  - -1.0
  gain: 0.9280971978369615
objects:
- id: o0
  type: apple
  at:
  - 0.7422764649802606
  - 0.4430451541416842
  yaw_deg: 0.3774184628742887
  pictogram: null
- id: o1
  type: lamp
  at:
  - 0.3385811614770608
  - -0.09631657166337759
  yaw_deg: 12.672330390767762
  pictogram: null
- id: o2
  type: mug-blue
  at:
  - 0.41915431430830724
  - 0.25892779839297325
  yaw_deg: -21.415513040090815
  pictogram: null
- id: o3
  type: mug-blue
  at:
  - 0.4061382202066314
  - -0.44926852046121407
  yaw_deg: -8.885456603870313
  pictogram:
    task: place
    size: 0.06760041485961564
    facing_deg: 200.96965297969496
    height: null
    tilt_deg: 7.3122153375331544
