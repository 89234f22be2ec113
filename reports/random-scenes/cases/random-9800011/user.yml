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
  - 8.328993610116214
  - 12.030768547945643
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
      - 38
      - 209
      - 60
      accent:
      - 235
      - 194
      - 60
      text: null
      seed: 9208277183726889035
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
  ambient: 0.5114911465653253
  diffuse: 0.7050944836827701
  direction:
  - -0.11744357830348906
  - -0.18928254819978574
  - -1.0
  gain: 0.8914066025227053
objects:
- id: o0
  type: hairbrush
  at:
  - 0.6342377505642081
  - -0.27582927429373943
  yaw_deg: 17.678254819193825
  pictogram:
    task: place
    size: 0.06964661637547184
    facing_deg: 145.51743435443353
    height: null
    tilt_deg: 2.771770423339781
- id: o1
  type: plate
  at:
  - 0.8688646617148942
  - 0.029563380499165872
  yaw_deg: -18.576137811562752
  pictogram:
    task: eat
    size: 0.05049147410295528
    facing_deg: 155.43101042740741
    height: null
    tilt_deg: 12.028053002865477
- id: o2
  type: mug-blue
  at:
  - 0.9147387096714883
  - 0.3902279625328753
  yaw_deg: 17.74850340901863
  pictogram: null
- id: o3
  type: lamp
  at:
  - 0.32569383321856943
  - 0.4046709213544434
  yaw_deg: 1.4086418486684735
  pictogram:
    task: switch-light
    size: 0.05342685683442022
    facing_deg: 190.4500559782912
    height: null
    tilt_deg: 13.120189397646351
