table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    pattern:
      kind: stripes
      base:
      - 134
      - 219
      - 224
      accent:
      - 236
      - 149
      - 61
      text: null
      seed: 7123909105754438735
  repeat:
  - 7.643047281450315
  - 11.039957184317121
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: stripes
      base:
      - 175
      - 206
      - 20
      accent:
      - 203
      - 165
      - 145
      text: null
      seed: 10123519247199130513
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 30
      - 204
      - 165
      accent:
      - 109
      - 197
      - 206
      text: null
      seed: 4451931886471633873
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
  ambient: 0.44552999882739536
  diffuse: 0.42953288717571386
  direction:
  - 0.7345179012390604
  - -0.07266544542808762
  - -1.0
  gain: 0.853089980605465
objects:
- id: o0
  type: bottle-water
  at:
  - 0.7735942577477312
  - 0.38571833221385177
  yaw_deg: 2.95256993446295
  pictogram:
    task: drink
    size: 0.042318829205076784
    facing_deg: 149.01769783571405
    height: null
    tilt_deg: 7.300137500514103
- id: o1
  type: cup-red
  at:
  - 0.4115423614848215
  - 0.12331208221350574
  yaw_deg: 11.863665632676799
  pictogram:
    task: fill-cup
    size: 0.06246134512053718
    facing_deg: 171.24373332262923
    height: null
    tilt_deg: 5.909086563302721
- id: o2
  type: mug-white
  at:
  - 0.6437577396421512
  - 0.2771902391516952
  yaw_deg: 21.365123764658534
  pictogram:
    task: pick
    size: 0.056174012676237686
    facing_deg: 203.1750062943538
    height: null
    tilt_deg: 8.317256233981656
- id: o3
  type: book
  at:
  - 0.5438598370806551
  - -0.2904027808910647
  yaw_deg: 28.49767830528271
  pictogram:
    task: drink
    size: 0.045663223392616886
    facing_deg: 148.46434172194128
    height: null
    tilt_deg: 1.3516937827730757
- id: o4
  type: cup-red
  at:
  - 0.7622864576167696
  - -0.24032976193647962
  yaw_deg: -4.468688561967685
  pictogram:
    task: place
    size: 0.0432722795000375
    facing_deg: 166.61771178529725
    height: null
    tilt_deg: 10.852957886485783
