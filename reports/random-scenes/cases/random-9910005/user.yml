table:
  size:
  - 0.9
  - 1.3
  centre:
  - 0.62
  - 0.0
  texture:
    photo:
      file: opencv:starry_night.jpg
      crop: null
  repeat:
  - 4.275166223026741
  - 6.175240099927514
room:
  wall_x: 1.45
  floor_z: -0.74
  wall:
    pattern:
      kind: checks
      base:
      - 61
      - 153
      - 176
      accent:
      - 76
      - 169
      - 44
      text: null
      seed: 4483842725670411249
  wall_repeat:
  - 80.0
  - 40.0
  floor:
    pattern:
      kind: stripes
      base:
      - 227
      - 142
      - 132
      accent:
      - 181
      - 197
      - 205
      text: null
      seed: 9901854640135030571
  floor_repeat:
  - 120.0
  - 120.0
  posters:
  - texture:
      photo:
        file: skimage:grass.png
        crop: null
    centre:
    - 0.25
    - 0.45
    size:
    - 0.5
    - 0.4
lighting:
  ambient: 0.658788011070064
  diffuse: 0.5303520509558401
  direction:
  - 0.6260785666460824
  - 0.6756504041697327
  - -1.0
  gain: 0.7201280053721963
objects:
- id: o0
  type: spoon
  at:
  - 0.8739237953009109
  - -0.3604043597702219
  yaw_deg: 21.569812422092696
  pictogram:
    task: place
    size: 0.062288889113813986
    facing_deg: 162.38937357293202
    height: null
    tilt_deg: 1.1394920243726858
- id: o1
  type: apple
  at:
  - 0.3716796042067183
  - -0.30198898899671894
  yaw_deg: -14.151242123563978
  pictogram: null
- id: o2
  type: mug-white
  at:
  - 0.6954228782492923
  - 0.4114062811652705
  yaw_deg: 26.317066788381467
  pictogram:
    task: pick
    size: 0.05010794213064357
    facing_deg: 172.6219316189721
    height: null
    tilt_deg: 3.3304709357754314
- id: o3
  type: tea-box
  at:
  - 0.4304523989606928
  - -0.4554678348709712
  yaw_deg: -14.10371965402248
  pictogram:
    task: pick
    size: 0.06834993004283238
    facing_deg: 176.39864860601844
    height: null
    tilt_deg: 2.315950909346922
- id: o4
  type: lamp
  at:
  - 0.4119911117302826
  - -0.04020452002520632
  yaw_deg: 26.166765479191497
  pictogram:
    task: switch-light
    size: 0.05263503959313108
    facing_deg: 174.08464120952573
    height: null
    tilt_deg: 12.225375929562151
